<robot name="random06">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
	</link>
	<link name="22.22_body_1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22.22_body_1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22.22_body_1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="22.22_body_2">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="22.22_body_2_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="22.22_body_2_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="22.22_body_3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22.22_body_3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22.22_body_3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="21.21_body_1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="21.21_body_1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="21.21_body_1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="21.21_body_2">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="21.21_body_2_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="21.21_body_2_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="21.21_body_3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="21.21_body_3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="21.21_body_3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="15.15">
		<inertial>
			<origin xyz="-0.00018 -0.0477 -0.071" rpy="3.141592653589793 0.0 0.0" />
			<mass value="1.0" />
			<inertia ixx="0.013909" ixy="3e-06" ixz="6e-06" iyy="0.010894" iyz="-0.005211" izz="0.003893" />
		</inertial>
		<visual name="15.15_visual">
			<origin xyz="-3.273093307800421e-16 -0.1013 -0.11990000000000035" rpy="-1.570796326794893 3.3306690738754696e-15 -3.3306690738754696e-15" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L9.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="15.15_collision">
			<origin xyz="-3.273093307800421e-16 -0.1013 -0.11990000000000035" rpy="-1.570796326794893 3.3306690738754696e-15 -3.3306690738754696e-15" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L9.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="22-1.22_body_1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22-1.22_body_1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22-1.22_body_1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="22-1.22_body_2">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="22-1.22_body_2_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="22-1.22_body_2_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="22-1.22_body_3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22-1.22_body_3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22-1.22_body_3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="12.12">
		<inertial>
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 0.0" />
			<mass value="1.4" />
			<inertia ixx="0.004" ixy="0.0" ixz="0.0" iyy="0.0039" iyz="0.0" izz="0.0006" />
		</inertial>
		<visual name="12.12_visual">
			<origin xyz="0.0 0.0 -0.163" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L3.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="12.12_collision">
			<origin xyz="0.0 0.0 -0.163" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L3.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="12.12.12_distal_connector.body" />
	<joint name="22.22_body_1.22_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="22.22_body_1" />
	</joint>
	<joint name="22.22_joint_1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22.22_body_1" />
		<child link="22.22_body_2" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="22.22_joint_2" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="22.22_body_2" />
		<child link="22.22_body_3" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="21.21_body_1.21_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22.22_body_3" />
		<child link="21.21_body_1" />
	</joint>
	<joint name="21.21_joint_1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="21.21_body_1" />
		<child link="21.21_body_2" />
		<axis xyz="0 0 1" />
		<dynamics damping="15.68" friction="7.14" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="21.21_joint_2" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="21.21_body_2" />
		<child link="21.21_body_3" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.91" friction="5.1" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="15.15.15_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="21.21_body_3" />
		<child link="15.15" />
	</joint>
	<joint name="22-1.22_body_1.22_proximal_connector" type="fixed">
		<origin xyz="0.0 -0.1013 -0.1199" rpy="1.5707963267948966 0.0 0.0" />
		<parent link="15.15" />
		<child link="22-1.22_body_1" />
	</joint>
	<joint name="22-1.22_joint_1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22-1.22_body_1" />
		<child link="22-1.22_body_2" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="22-1.22_joint_2" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="22-1.22_body_2" />
		<child link="22-1.22_body_3" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="12.12.12_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22-1.22_body_3" />
		<child link="12.12" />
	</joint>
	<joint name="12.12.12_distal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.163" rpy="3.141592653589793 0.0 0.0" />
		<parent link="12.12" />
		<child link="12.12.12_distal_connector.body" />
	</joint>
</robot>