<robot name="random21">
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
	<link name="23__twist2.23_body_1__twist2">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="23__twist2.23_body_1__twist2_visual">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23__twist2.23_body_1__twist2_collision">
			<origin xyz="0.0 0.0 -0.022500000000000003" rpy="3.141592653589793 0.0 -0.5235987755982985" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</collision>
	</link>
	<link name="23__twist2.23_body_2__twist2">
		<inertial>
			<origin xyz="0.0 0.011800000000000005 0.06280000000000001" rpy="-1.5707963267948966 0.0 0.0" />
			<mass value="1.8" />
			<inertia ixx="0.01282" ixy="0.0" ixz="0.0" iyy="0.0112" iyz="0.0" izz="0.0032" />
		</inertial>
		<visual name="23__twist2.23_body_2__twist2_visual">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</visual>
		<collision name="23__twist2.23_body_2__twist2_collision">
			<origin xyz="0.0 -0.015 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
			<geometry>
				<sphere radius="0.07" />
			</geometry>
		</collision>
	</link>
	<link name="23__twist2.23_body_3__twist2">
		<inertial>
			<origin xyz="0.0 0.0 0.01" rpy="0.0 0.0 0.0" />
			<mass value="0.1" />
			<inertia ixx="3.07e-05" ixy="0.0" ixz="0.0" iyy="3.07e-05" iyz="0.0" izz="3.31e-05" />
		</inertial>
		<visual name="23__twist2.23_body_3__twist2_visual">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
			</geometry>
		</visual>
		<collision name="23__twist2.23_body_3__twist2_collision">
			<origin xyz="0.0 0.0 -0.0175" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.035" length="0.035" />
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
	<joint name="23__twist2.23_body_1__twist2.23_proximal_connector__twist2" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22__twist1.22_body_3__twist1" />
		<child link="23__twist2.23_body_1__twist2" />
	</joint>
	<joint name="23__twist2.23_joint_1__twist2" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -0.5235987755982985" />
		<parent link="23__twist2.23_body_1__twist2" />
		<child link="23__twist2.23_body_2__twist2" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.45" friction="2.12" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="23__twist2.23_joint_2__twist2" type="revolute">
		<origin xyz="0.0 0.0748 0.0748" rpy="-1.5707963267948966 0.0 0.0" />
		<parent link="23__twist2.23_body_2__twist2" />
		<child link="23__twist2.23_body_3__twist2" />
		<axis xyz="0 0 1" />
		<dynamics damping="4.67" friction="2.33" />
		<limit lower="-2.9671" upper="2.9671" effort="40.0" velocity="1.2566" />
	</joint>
	<joint name="6.6.6_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23__twist2.23_body_3__twist2" />
		<child link="6.6" />
	</joint>
	<joint name="22.22_body_1.22_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.064" rpy="0.0 0.0 0.0" />
		<parent link="6.6" />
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
	<joint name="16.16.16_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22.22_body_3" />
		<child link="16.16" />
	</joint>
	<joint name="16.16.16_distal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.085" rpy="3.141592653589793 0.0 0.0" />
		<parent link="16.16" />
		<child link="16.16.16_distal_connector.body" />
	</joint>
</robot>