<robot name="random11">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
	</link>
	<link name="4.4">
		<inertial>
			<origin xyz="0.0 0.175 -0.0132" rpy="3.141592653589793 0.0 0.0" />
			<mass value="1.62" />
			<inertia ixx="0.074338" ixy="1e-06" ixz="-6e-06" iyy="0.017132" iyz="0.003742" izz="0.074338" />
		</inertial>
		<visual name="4.4_visual">
			<origin xyz="-1.2220184685950967e-15 0.35 0.0" rpy="1.1281287467401296e-29 -3.1086244689504383e-15 -1.8216880036222622e-44" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L1.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="4.4_collision">
			<origin xyz="-1.2220184685950967e-15 0.35 0.0" rpy="1.1281287467401296e-29 -3.1086244689504383e-15 -1.8216880036222622e-44" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L1.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="29.29_body_1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29.29_body_1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29.29_body_1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="29.29_body_2">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="29.29_body_2_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="29.29_body_2_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="29.29_body_3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29.29_body_3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29.29_body_3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="4-1.4">
		<inertial>
			<origin xyz="0.0 0.175 -0.0132" rpy="3.141592653589793 0.0 0.0" />
			<mass value="1.62" />
			<inertia ixx="0.074338" ixy="1e-06" ixz="-6e-06" iyy="0.017132" iyz="0.003742" izz="0.074338" />
		</inertial>
		<visual name="4-1.4_visual">
			<origin xyz="-1.2220184685950967e-15 0.35 0.0" rpy="1.1281287467401296e-29 -3.1086244689504383e-15 -1.8216880036222622e-44" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L1.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="4-1.4_collision">
			<origin xyz="-1.2220184685950967e-15 0.35 0.0" rpy="1.1281287467401296e-29 -3.1086244689504383e-15 -1.8216880036222622e-44" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L1.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="101__twist4.101__twist4">
		<inertial>
			<origin xyz="0.0 0.0 -0.04286625" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<mass value="0.347" />
			<inertia ixx="0.00085927" ixy="0.0" ixz="0.0" iyy="0.00085927" iyz="0.0" izz="6.849e-05" />
		</inertial>
		<visual name="101__twist4.101__twist4_visual">
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L11.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="101__twist4.101__twist4_collision">
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L11.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="101__twist4.101__twist4.101_distal_connector__twist4.body" />
	<joint name="4.4.4_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="4.4" />
	</joint>
	<joint name="29.29_body_1.29_proximal_connector" type="fixed">
		<origin xyz="0.0 0.35 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="4.4" />
		<child link="29.29_body_1" />
	</joint>
	<joint name="29.29_joint_1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29.29_body_1" />
		<child link="29.29_body_2" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="29.29_joint_2" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="29.29_body_2" />
		<child link="29.29_body_3" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="4-1.4.4_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29.29_body_3" />
		<child link="4-1.4" />
	</joint>
	<joint name="101__twist4.101__twist4.101_proximal_connector__twist4" type="fixed">
		<origin xyz="0.0 0.35 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="4-1.4" />
		<child link="101__twist4.101__twist4" />
	</joint>
	<joint name="101__twist4.101__twist4.101_distal_connector__twist4" type="fixed">
		<origin xyz="0.0 0.0 -0.068" rpy="3.141592653589793 0.0 -1.5707963267948966" />
		<parent link="101__twist4.101__twist4" />
		<child link="101__twist4.101__twist4.101_distal_connector__twist4.body" />
	</joint>
</robot>