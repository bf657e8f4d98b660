<robot name="random13">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
	</link>
	<link name="22__twist1.22_body_1__twist1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22__twist1.22_body_1__twist1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22__twist1.22_body_1__twist1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="22__twist1.22_body_2__twist1">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="22__twist1.22_body_2__twist1_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="22__twist1.22_body_2__twist1_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="22__twist1.22_body_3__twist1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22__twist1.22_body_3__twist1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22__twist1.22_body_3__twist1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="4__twist2.4__twist2">
		<inertial>
			<origin xyz="-0.175 0.0 -0.0132" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<mass value="1.62" />
			<inertia ixx="0.074338" ixy="1e-06" ixz="-6e-06" iyy="0.017132" iyz="0.003742" izz="0.074338" />
		</inertial>
		<visual name="4__twist2.4__twist2_visual">
			<origin xyz="-0.35 -1.2220184685950967e-15 0.0" rpy="0.0 -3.1086244689504383e-15 1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L1.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="4__twist2.4__twist2_collision">
			<origin xyz="-0.35 -1.2220184685950967e-15 0.0" rpy="0.0 -3.1086244689504383e-15 1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L1.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="16__twist3.16__twist3">
		<inertial>
			<origin xyz="0.0 0.0 -0.0256" rpy="3.141592653589793 0.0 -0.7853981633974498" />
			<mass value="0.244" />
			<inertia ixx="0.0001303" ixy="0.0" ixz="0.0" iyy="0.0001303" iyz="0.0" izz="0.0001148" />
		</inertial>
		<visual name="16__twist3.16__twist3_visual">
			<origin xyz="0.0 0.0 -0.0425" rpy="3.141592653589793 0.0 -0.7853981633974498" />
			<geometry>
				<cylinder radius="0.045" length="0.085" />
			</geometry>
		</visual>
		<collision name="16__twist3.16__twist3_collision">
			<origin xyz="0.0 0.0 -0.0425" rpy="3.141592653589793 0.0 -0.7853981633974498" />
			<geometry>
				<cylinder radius="0.045" length="0.085" />
			</geometry>
		</collision>
	</link>
	<link name="16__twist3.16__twist3.16_distal_connector__twist3.body" />
	<joint name="22__twist1.22_body_1__twist1.22_proximal_connector__twist1" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="22__twist1.22_body_1__twist1" />
	</joint>
	<joint name="22__twist1.22_joint_1__twist1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
		<parent link="22__twist1.22_body_1__twist1" />
		<child link="22__twist1.22_body_2__twist1" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="22__twist1.22_joint_2__twist1" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="22__twist1.22_body_2__twist1" />
		<child link="22__twist1.22_body_3__twist1" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="4__twist2.4__twist2.4_proximal_connector__twist2" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22__twist1.22_body_3__twist1" />
		<child link="4__twist2.4__twist2" />
	</joint>
	<joint name="16__twist3.16__twist3.16_proximal_connector__twist3" type="fixed">
		<origin xyz="-0.35 0.0 0.0" rpy="3.141592653589793 0.0 1.5707963267948966" />
		<parent link="4__twist2.4__twist2" />
		<child link="16__twist3.16__twist3" />
	</joint>
	<joint name="16__twist3.16__twist3.16_distal_connector__twist3" type="fixed">
		<origin xyz="0.0 0.0 -0.085" rpy="3.141592653589793 0.0 -0.7853981633974498" />
		<parent link="16__twist3.16__twist3" />
		<child link="16__twist3.16__twist3.16_distal_connector__twist3.body" />
	</joint>
</robot>