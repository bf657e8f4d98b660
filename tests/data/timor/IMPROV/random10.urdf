<robot name="random10">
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
	<link name="22__twist2.22_body_1__twist2">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22__twist2.22_body_1__twist2_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22__twist2.22_body_1__twist2_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 1.5707963267948966" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</collision>
	</link>
	<link name="22__twist2.22_body_2__twist2">
		<inertial>
			<origin xyz="0.0 0.019299999999999998 0.0833" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="3.9" />
			<inertia ixx="0.042799" ixy="0.0" ixz="0.0" iyy="0.037801" iyz="0.0" izz="0.010997" />
		</inertial>
		<visual name="22__twist2.22_body_2__twist2_visual">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</visual>
		<collision name="22__twist2.22_body_2__twist2_collision">
			<origin xyz="0.0 -0.015 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.09" />
			</geometry>
		</collision>
	</link>
	<link name="22__twist2.22_body_3__twist2">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="22__twist2.22_body_3__twist2_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="22__twist2.22_body_3__twist2_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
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
	<link name="6.6">
		<inertial>
			<origin xyz="0.0 0.0 -0.032" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.15" />
			<inertia ixx="0.000174" ixy="0.0" ixz="0.0" iyy="0.000174" iyz="0.0" izz="6.4e-05" />
		</inertial>
		<visual name="6.6_visual">
			<origin xyz="0.0 3.91886975727153e-18 -0.032" rpy="-1.2246467991473532e-16 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.064" />
			</geometry>
		</visual>
		<collision name="6.6_collision">
			<origin xyz="0.0 3.91886975727153e-18 -0.032" rpy="-1.2246467991473532e-16 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.064" />
			</geometry>
		</collision>
	</link>
	<link name="13__twist6.13__twist6">
		<inertial>
			<origin xyz="0.0 0.0 -0.04" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="1.4" />
			<inertia ixx="0.004" ixy="0.0" ixz="0.0" iyy="0.0039" iyz="0.0" izz="0.0006" />
		</inertial>
		<visual name="13__twist6.13__twist6_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</visual>
		<collision name="13__twist6.13__twist6_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</collision>
	</link>
	<link name="13__twist6.13__twist6.13_distal_connector__twist6.body" />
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
	<joint name="22__twist2.22_body_1__twist2.22_proximal_connector__twist2" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22.22_body_3" />
		<child link="22__twist2.22_body_1__twist2" />
	</joint>
	<joint name="22__twist2.22_joint_1__twist2" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 1.5707963267948966" />
		<parent link="22__twist2.22_body_1__twist2" />
		<child link="22__twist2.22_body_2__twist2" />
		<axis xyz="0 0 1" />
		<dynamics damping="17.89" friction="6.84" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="22__twist2.22_joint_2__twist2" type="revolute">
		<origin xyz="0.0 0.1013 0.1013" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="22__twist2.22_body_2__twist2" />
		<child link="22__twist2.22_body_3__twist2" />
		<axis xyz="0 0 1" />
		<dynamics damping="13.63" friction="6.91" />
		<limit lower="-2.9671" upper="2.9671" effort="75.504" velocity="1.2566" />
	</joint>
	<joint name="22-1.22_body_1.22_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22__twist2.22_body_3__twist2" />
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
	<joint name="29.29_body_1.29_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22-1.22_body_3" />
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
	<joint name="6.6.6_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="29.29_body_3" />
		<child link="6.6" />
	</joint>
	<joint name="13__twist6.13__twist6.13_proximal_connector__twist6" type="fixed">
		<origin xyz="0.0 0.0 -0.064" rpy="0.0 0.0 0.0" />
		<parent link="6.6" />
		<child link="13__twist6.13__twist6" />
	</joint>
	<joint name="13__twist6.13__twist6.13_distal_connector__twist6" type="fixed">
		<origin xyz="0.0 0.0 -0.24" rpy="3.141592653589793 0.0 3.141592653589793" />
		<parent link="13__twist6.13__twist6" />
		<child link="13__twist6.13__twist6.13_distal_connector__twist6.body" />
	</joint>
</robot>