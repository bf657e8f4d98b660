<robot name="random16">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
	</link>
	<link name="8__twist1.8__twist1">
		<inertial>
			<origin xyz="0.0 0.0 -0.052" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<mass value="0.19" />
			<inertia ixx="0.000555" ixy="0.0" ixz="0.0" iyy="0.000555" iyz="0.0" izz="8.5e-05" />
		</inertial>
		<visual name="8__twist1.8__twist1_visual">
			<origin xyz="3.1840816777831182e-18 5.514991241369525e-18 -0.052" rpy="-1.1102230246251565e-16 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.035" length="0.104" />
			</geometry>
		</visual>
		<collision name="8__twist1.8__twist1_collision">
			<origin xyz="3.1840816777831182e-18 5.514991241369525e-18 -0.052" rpy="-1.1102230246251565e-16 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.035" length="0.104" />
			</geometry>
		</collision>
	</link>
	<link name="14__twist2.14__twist2">
		<inertial>
			<origin xyz="-0.175 0.0 -0.0132" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<mass value="1.62" />
			<inertia ixx="0.074338" ixy="1e-06" ixz="-6e-06" iyy="0.017132" iyz="0.003742" izz="0.074338" />
		</inertial>
		<visual name="14__twist2.14__twist2_visual">
			<origin xyz="-0.2 -6.982962677686267e-16 0.0" rpy="0.0 -3.1086244689504383e-15 1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L8.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="14__twist2.14__twist2_collision">
			<origin xyz="-0.2 -6.982962677686267e-16 0.0" rpy="0.0 -3.1086244689504383e-15 1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L8.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="22__twist3.22_body_1__twist3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22__twist3.22_body_1__twist3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22__twist3.22_body_1__twist3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="22__twist3.22_body_2__twist3">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="22__twist3.22_body_2__twist3_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="22__twist3.22_body_2__twist3_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="22__twist3.22_body_3__twist3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22__twist3.22_body_3__twist3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22__twist3.22_body_3__twist3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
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
	<joint name="8__twist1.8__twist1.8_proximal_connector__twist1" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="8__twist1.8__twist1" />
	</joint>
	<joint name="14__twist2.14__twist2.14_proximal_connector__twist2" type="fixed">
		<origin xyz="0.0 0.0 -0.104" rpy="0.0 0.0 -0.5235987755982985" />
		<parent link="8__twist1.8__twist1" />
		<child link="14__twist2.14__twist2" />
	</joint>
	<joint name="22__twist3.22_body_1__twist3.22_proximal_connector__twist3" type="fixed">
		<origin xyz="-0.2 0.0 0.0" rpy="3.141592653589793 0.0 1.5707963267948966" />
		<parent link="14__twist2.14__twist2" />
		<child link="22__twist3.22_body_1__twist3" />
	</joint>
	<joint name="22__twist3.22_joint_1__twist3" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -0.5235987755982985" />
		<parent link="22__twist3.22_body_1__twist3" />
		<child link="22__twist3.22_body_2__twist3" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="22__twist3.22_joint_2__twist3" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="22__twist3.22_body_2__twist3" />
		<child link="22__twist3.22_body_3__twist3" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="29.29_body_1.29_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22__twist3.22_body_3__twist3" />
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
	<joint name="101.101.101_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29.29_body_3" />
		<child link="101.101" />
	</joint>
	<joint name="101.101.101_distal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.068" rpy="3.141592653589793 0.0 0.0" />
		<parent link="101.101" />
		<child link="101.101.101_distal_connector.body" />
	</joint>
</robot>