<robot name="random00">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
	</link>
	<link name="8.8">
		<inertial>
			<origin xyz="0.0 0.0 -0.052" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.19" />
			<inertia ixx="0.000555" ixy="0.0" ixz="0.0" iyy="0.000555" iyz="0.0" izz="8.5e-05" />
		</inertial>
		<visual name="8.8_visual">
			<origin xyz="0.0 6.3681633555662364e-18 -0.052" rpy="-1.2246467991473532e-16 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.104" />
			</geometry>
		</visual>
		<collision name="8.8_collision">
			<origin xyz="0.0 6.3681633555662364e-18 -0.052" rpy="-1.2246467991473532e-16 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.104" />
			</geometry>
		</collision>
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
	<link name="12__twist3.12__twist3">
		<inertial>
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<mass value="1.4" />
			<inertia ixx="0.004" ixy="0.0" ixz="0.0" iyy="0.0039" iyz="0.0" izz="0.0006" />
		</inertial>
		<visual name="12__twist3.12__twist3_visual">
			<origin xyz="0.0 0.0 -0.163" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L3.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="12__twist3.12__twist3_collision">
			<origin xyz="0.0 0.0 -0.163" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L3.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="12__twist3.12__twist3.12_distal_connector__twist3.body" />
	<joint name="8.8.8_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="8.8" />
	</joint>
	<joint name="22.22_body_1.22_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.104" rpy="0.0 0.0 0.0" />
		<parent link="8.8" />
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
	<joint name="12__twist3.12__twist3.12_proximal_connector__twist3" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22.22_body_3" />
		<child link="12__twist3.12__twist3" />
	</joint>
	<joint name="12__twist3.12__twist3.12_distal_connector__twist3" type="fixed">
		<origin xyz="0.0 0.0 -0.163" rpy="3.141592653589793 0.0 -0.5235987755982985" />
		<parent link="12__twist3.12__twist3" />
		<child link="12__twist3.12__twist3.12_distal_connector__twist3.body" />
	</joint>
</robot>