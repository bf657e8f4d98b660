<robot name="random14">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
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
	<link name="16__twist3.16__twist3">
		<inertial>
			<origin xyz="0.0 0.0 -0.0256" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="0.244" />
			<inertia ixx="0.0001303" ixy="0.0" ixz="0.0" iyy="0.0001303" iyz="0.0" izz="0.0001148" />
		</inertial>
		<visual name="16__twist3.16__twist3_visual">
			<origin xyz="0.0 0.0 -0.0425" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.045" length="0.085" />
			</geometry>
		</visual>
		<collision name="16__twist3.16__twist3_collision">
			<origin xyz="0.0 0.0 -0.0425" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.045" length="0.085" />
			</geometry>
		</collision>
	</link>
	<link name="16__twist3.16__twist3.16_distal_connector__twist3.body" />
	<joint name="15.15.15_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="15.15" />
	</joint>
	<joint name="23.23_body_1.23_proximal_connector" type="fixed">
		<origin xyz="0.0 -0.1013 -0.1199" rpy="1.5707963267948966 0.0 0.0" />
		<parent link="15.15" />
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
	<joint name="16__twist3.16__twist3.16_proximal_connector__twist3" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23.23_body_3" />
		<child link="16__twist3.16__twist3" />
	</joint>
	<joint name="16__twist3.16__twist3.16_distal_connector__twist3" type="fixed">
		<origin xyz="0.0 0.0 -0.085" rpy="3.141592653589793 0.0 3.141592653589793" />
		<parent link="16__twist3.16__twist3" />
		<child link="16__twist3.16__twist3.16_distal_connector__twist3.body" />
	</joint>
</robot>