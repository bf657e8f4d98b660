<robot name="random17">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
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
	<link name="29-1.29_body_1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29-1.29_body_1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29-1.29_body_1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="29-1.29_body_2">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="29-1.29_body_2_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="29-1.29_body_2_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="29-1.29_body_3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29-1.29_body_3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29-1.29_body_3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="4__twist4.4__twist4">
		<inertial>
			<origin xyz="0.175 0.0 -0.0132" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<mass value="1.62" />
			<inertia ixx="0.074338" ixy="1e-06" ixz="-6e-06" iyy="0.017132" iyz="0.003742" izz="0.074338" />
		</inertial>
		<visual name="4__twist4.4__twist4_visual">
			<origin xyz="0.35 1.2220184685950967e-15 0.0" rpy="0.0 -3.1086244689504383e-15 -1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/L1.stl" scale="1.0 1.0 1.0" />
			</geometry>
		</visual>
		<collision name="4__twist4.4__twist4_collision">
			<origin xyz="0.35 1.2220184685950967e-15 0.0" rpy="0.0 -3.1086244689504383e-15 -1.5707963267948966" />
			<geometry>
				<mesh filename="package://IMPROV/STLfiles/convexDecompose/L1.stl.wrl" scale="1.0 1.0 1.0" />
			</geometry>
		</collision>
	</link>
	<link name="23-1.23_body_1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="23-1.23_body_1_visual">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23-1.23_body_1_collision">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</collision>
	</link>
	<link name="23-1.23_body_2">
		<inertial>
			<origin xyz="0.0 0.011800000000000005 0.06280000000000001" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="1.8" />
			<inertia ixx="0.01282" ixy="0.0" ixz="0.0" iyy="0.0112" iyz="0.0" izz="0.0032" />
		</inertial>
		<visual name="23-1.23_body_2_visual">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</visual>
		<collision name="23-1.23_body_2_collision">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</collision>
	</link>
	<link name="23-1.23_body_3">
		<inertial>
			<origin xyz="0.0 0.0 0.01" rpy="0.0 0.0 0.0" />
			<mass value="0.1" />
			<inertia ixx="3.07e-05" ixy="0.0" ixz="0.0" iyy="3.07e-05" iyz="0.0" izz="3.31e-05" />
		</inertial>
		<visual name="23-1.23_body_3_visual">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23-1.23_body_3_collision">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</collision>
	</link>
	<link name="29__twist6.29_body_1__twist6">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29__twist6.29_body_1__twist6_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29__twist6.29_body_1__twist6_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="29__twist6.29_body_2__twist6">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="29__twist6.29_body_2__twist6_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="29__twist6.29_body_2__twist6_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="29__twist6.29_body_3__twist6">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29__twist6.29_body_3__twist6_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29__twist6.29_body_3__twist6_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="16.16">
		<inertial>
			<origin xyz="0.0 0.0 -0.0256" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.244" />
			<inertia ixx="0.0001303" ixy="0.0" ixz="0.0" iyy="0.0001303" iyz="0.0" izz="0.0001148" />
		</inertial>
		<visual name="16.16_visual">
			<origin xyz="0.0 0.0 -0.0425" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.085" />
			</geometry>
		</visual>
		<collision name="16.16_collision">
			<origin xyz="0.0 0.0 -0.0425" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.085" />
			</geometry>
		</collision>
	</link>
	<link name="16.16.16_distal_connector.body" />
	<joint name="23.23_body_1.23_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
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
	<joint name="29.29_body_1.29_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23.23_body_3" />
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
	<joint name="29-1.29_body_1.29_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29.29_body_3" />
		<child link="29-1.29_body_1" />
	</joint>
	<joint name="29-1.29_joint_1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29-1.29_body_1" />
		<child link="29-1.29_body_2" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="29-1.29_joint_2" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="29-1.29_body_2" />
		<child link="29-1.29_body_3" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="4__twist4.4__twist4.4_proximal_connector__twist4" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29-1.29_body_3" />
		<child link="4__twist4.4__twist4" />
	</joint>
	<joint name="23-1.23_body_1.23_proximal_connector" type="fixed">
		<origin xyz="0.35 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
		<parent link="4__twist4.4__twist4" />
		<child link="23-1.23_body_1" />
	</joint>
	<joint name="23-1.23_joint_1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23-1.23_body_1" />
		<child link="23-1.23_body_2" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.45" friction="2.12" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="23-1.23_joint_2" type="revolute">
		<origin xyz="0.0 0.0748 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="23-1.23_body_2" />
		<child link="23-1.23_body_3" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.67" friction="2.33" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="29__twist6.29_body_1__twist6.29_proximal_connector__twist6" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23-1.23_body_3" />
		<child link="29__twist6.29_body_1__twist6" />
	</joint>
	<joint name="29__twist6.29_joint_1__twist6" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -0.5235987755982985" />
		<parent link="29__twist6.29_body_1__twist6" />
		<child link="29__twist6.29_body_2__twist6" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="29__twist6.29_joint_2__twist6" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="29__twist6.29_body_2__twist6" />
		<child link="29__twist6.29_body_3__twist6" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="16.16.16_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29__twist6.29_body_3__twist6" />
		<child link="16.16" />
	</joint>
	<joint name="16.16.16_distal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.085" rpy="3.141592653589793 0.0 0.0" />
		<parent link="16.16" />
		<child link="16.16.16_distal_connector.body" />
	</joint>
</robot>