<robot name="improv4">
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
	<link name="14.14">
		<inertial>
			<origin xyz="0.0 0.175 -0.0132" rpy="3.141592653589793 0.0 0.0" />
			<mass value="1.62" />
			<inertia ixx="0.074338" ixy="1e-06" ixz="-6e-06" iyy="0.017132" iyz="0.003742" izz="0.074338" />
		</inertial>
		<visual name="14.14_visual">
			<origin xyz="-6.982962677686267e-16 0.2 0.0" rpy="1.1281287467401296e-29 -3.1086244689504383e-15 -1.8216880036222622e-44" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L8.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="14.14_collision">
			<origin xyz="-6.982962677686267e-16 0.2 0.0" rpy="1.1281287467401296e-29 -3.1086244689504383e-15 -1.8216880036222622e-44" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L8.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="23__twist3.23_body_1__twist3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="23__twist3.23_body_1__twist3_visual">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23__twist3.23_body_1__twist3_collision">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</collision>
	</link>
	<link name="23__twist3.23_body_2__twist3">
		<inertial>
			<origin xyz="0.0 0.011800000000000005 0.06280000000000001" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="1.8" />
			<inertia ixx="0.01282" ixy="0.0" ixz="0.0" iyy="0.0112" iyz="0.0" izz="0.0032" />
		</inertial>
		<visual name="23__twist3.23_body_2__twist3_visual">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</visual>
		<collision name="23__twist3.23_body_2__twist3_collision">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</collision>
	</link>
	<link name="23__twist3.23_body_3__twist3">
		<inertial>
			<origin xyz="0.0 0.0 0.01" rpy="0.0 0.0 0.0" />
			<mass value="0.1" />
			<inertia ixx="3.07e-05" ixy="0.0" ixz="0.0" iyy="3.07e-05" iyz="0.0" izz="3.31e-05" />
		</inertial>
		<visual name="23__twist3.23_body_3__twist3_visual">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23__twist3.23_body_3__twist3_collision">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</collision>
	</link>
	<link name="101.101">
		<inertial>
			<origin xyz="0.0 0.0 -0.04286625" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.347" />
			<inertia ixx="0.00085927" ixy="0.0" ixz="0.0" iyy="0.00085927" iyz="0.0" izz="6.849e-05" />
		</inertial>
		<visual name="101.101_visual">
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L11.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="101.101_collision">
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L11.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="101.101.101_distal_connector.body" />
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
	<joint name="14.14.14_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="21.21_body_3" />
		<child link="14.14" />
	</joint>
	<joint name="23__twist3.23_body_1__twist3.23_proximal_connector__twist3" type="fixed">
		<origin xyz="0.0 0.2 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="14.14" />
		<child link="23__twist3.23_body_1__twist3" />
	</joint>
	<joint name="23__twist3.23_joint_1__twist3" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
		<parent link="23__twist3.23_body_1__twist3" />
		<child link="23__twist3.23_body_2__twist3" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.45" friction="2.12" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="23__twist3.23_joint_2__twist3" type="revolute">
		<origin xyz="0.0 0.0748 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="23__twist3.23_body_2__twist3" />
		<child link="23__twist3.23_body_3__twist3" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.67" friction="2.33" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="101.101.101_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23__twist3.23_body_3__twist3" />
		<child link="101.101" />
	</joint>
	<joint name="101.101.101_distal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.068" rpy="3.141592653589793 0.0 0.0" />
		<parent link="101.101" />
		<child link="101.101.101_distal_connector.body" />
	</joint>
</robot>