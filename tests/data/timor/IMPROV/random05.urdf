<robot name="random05">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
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
	<link name="23.23_body_1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="23.23_body_1_visual">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23.23_body_1_collision">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</collision>
	</link>
	<link name="23.23_body_2">
		<inertial>
			<origin xyz="0.0 0.011800000000000005 0.06280000000000001" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="1.8" />
			<inertia ixx="0.01282" ixy="0.0" ixz="0.0" iyy="0.0112" iyz="0.0" izz="0.0032" />
		</inertial>
		<visual name="23.23_body_2_visual">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</visual>
		<collision name="23.23_body_2_collision">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</collision>
	</link>
	<link name="23.23_body_3">
		<inertial>
			<origin xyz="0.0 0.0 0.01" rpy="0.0 0.0 0.0" />
			<mass value="0.1" />
			<inertia ixx="3.07e-05" ixy="0.0" ixz="0.0" iyy="3.07e-05" iyz="0.0" izz="3.31e-05" />
		</inertial>
		<visual name="23.23_body_3_visual">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23.23_body_3_collision">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</collision>
	</link>
	<link name="13.13">
		<inertial>
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 0.0" />
			<mass value="1.4" />
			<inertia ixx="0.004" ixy="0.0" ixz="0.0" iyy="0.0039" iyz="0.0" izz="0.0006" />
		</inertial>
		<visual name="13.13_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</visual>
		<collision name="13.13_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</collision>
	</link>
	<link name="13.13.13_distal_connector.body" />
	<joint name="21.21_body_1.21_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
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
	<joint name="23.23_body_1.23_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="21.21_body_3" />
		<child link="23.23_body_1" />
	</joint>
	<joint name="23.23_joint_1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23.23_body_1" />
		<child link="23.23_body_2" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.45" friction="2.12" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="23.23_joint_2" type="revolute">
		<origin xyz="0.0 0.0748 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="23.23_body_2" />
		<child link="23.23_body_3" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.67" friction="2.33" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="13.13.13_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23.23_body_3" />
		<child link="13.13" />
	</joint>
	<joint name="13.13.13_distal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.24" rpy="3.141592653589793 0.0 0.0" />
		<parent link="13.13" />
		<child link="13.13.13_distal_connector.body" />
	</joint>
</robot>