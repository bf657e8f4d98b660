<robot name="random04">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
	</link>
	<link name="21__twist1.21_body_1__twist1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="21__twist1.21_body_1__twist1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="21__twist1.21_body_1__twist1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="21__twist1.21_body_2__twist1">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="21__twist1.21_body_2__twist1_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="21__twist1.21_body_2__twist1_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="21__twist1.21_body_3__twist1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="21__twist1.21_body_3__twist1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="21__twist1.21_body_3__twist1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="8__twist2.8__twist2">
		<inertial>
			<origin xyz="0.0 0.0 -0.052" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<mass value="0.19" />
			<inertia ixx="0.000555" ixy="0.0" ixz="0.0" iyy="0.000555" iyz="0.0" izz="8.5e-05" />
		</inertial>
		<visual name="8__twist2.8__twist2_visual">
			<origin xyz="3.1840816777831182e-18 5.514991241369525e-18 -0.052" rpy="-1.1102230246251565e-16 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.035" length="0.104" />
			</geometry>
		</visual>
		<collision name="8__twist2.8__twist2_collision">
			<origin xyz="3.1840816777831182e-18 5.514991241369525e-18 -0.052" rpy="-1.1102230246251565e-16 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.035" length="0.104" />
			</geometry>
		</collision>
	</link>
	<link name="29__twist3.29_body_1__twist3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29__twist3.29_body_1__twist3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29__twist3.29_body_1__twist3_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="29__twist3.29_body_2__twist3">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="29__twist3.29_body_2__twist3_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="29__twist3.29_body_2__twist3_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="29__twist3.29_body_3__twist3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="29__twist3.29_body_3__twist3_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="29__twist3.29_body_3__twist3_collision">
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
	<link name="13__twist5.13__twist5">
		<inertial>
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<mass value="1.4" />
			<inertia ixx="0.004" ixy="0.0" ixz="0.0" iyy="0.0039" iyz="0.0" izz="0.0006" />
		</inertial>
		<visual name="13__twist5.13__twist5_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</visual>
		<collision name="13__twist5.13__twist5_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</collision>
	</link>
	<link name="13__twist5.13__twist5.13_distal_connector__twist5.body" />
	<joint name="21__twist1.21_body_1__twist1.21_proximal_connector__twist1" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="21__twist1.21_body_1__twist1" />
	</joint>
	<joint name="21__twist1.21_joint_1__twist1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 1.5707963267948966" />
		<parent link="21__twist1.21_body_1__twist1" />
		<child link="21__twist1.21_body_2__twist1" />
		<axis xyz="0 0 1" />
		<dynamics damping="15.68" friction="7.14" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="21__twist1.21_joint_2__twist1" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="21__twist1.21_body_2__twist1" />
		<child link="21__twist1.21_body_3__twist1" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.91" friction="5.1" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="8__twist2.8__twist2.8_proximal_connector__twist2" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="21__twist1.21_body_3__twist1" />
		<child link="8__twist2.8__twist2" />
	</joint>
	<joint name="29__twist3.29_body_1__twist3.29_proximal_connector__twist3" type="fixed">
		<origin xyz="0.0 0.0 -0.104" rpy="0.0 0.0 -0.5235987755982985" />
		<parent link="8__twist2.8__twist2" />
		<child link="29__twist3.29_body_1__twist3" />
	</joint>
	<joint name="29__twist3.29_joint_1__twist3" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 3.141592653589793" />
		<parent link="29__twist3.29_body_1__twist3" />
		<child link="29__twist3.29_body_2__twist3" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="29__twist3.29_joint_2__twist3" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="29__twist3.29_body_2__twist3" />
		<child link="29__twist3.29_body_3__twist3" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="21.21_body_1.21_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29__twist3.29_body_3__twist3" />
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
	<joint name="13__twist5.13__twist5.13_proximal_connector__twist5" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="21.21_body_3" />
		<child link="13__twist5.13__twist5" />
	</joint>
	<joint name="13__twist5.13__twist5.13_distal_connector__twist5" type="fixed">
		<origin xyz="0.0 0.0 -0.24" rpy="3.141592653589793 0.0 -0.5235987755982985" />
		<parent link="13__twist5.13__twist5" />
		<child link="13__twist5.13__twist5.13_distal_connector__twist5.body" />
	</joint>
</robot>