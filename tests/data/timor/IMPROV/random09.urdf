<robot name="random09">
	<link name="1.1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
	</link>
	<link name="21__twist1.21_body_1__twist1">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="21__twist1.21_body_1__twist1_visual">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<cylinder radius="0.045" length="0.045" />
			</geometry>
		</visual>
		<collision name="21__twist1.21_body_1__twist1_collision">
			<origin xyz="0.0 0.0 -0.0225" rpy="3.141592653589793 0.0 -1.5707963267948966" />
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
	<link name="6__twist7.6__twist7">
		<inertial>
			<origin xyz="0.0 0.0 -0.032" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="0.15" />
			<inertia ixx="0.000174" ixy="0.0" ixz="0.0" iyy="0.000174" iyz="0.0" izz="6.4e-05" />
		</inertial>
		<visual name="6__twist7.6__twist7_visual">
			<origin xyz="0.0 -3.91886975727153e-18 -0.032" rpy="-2.220446049250313e-16 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.035" length="0.064" />
			</geometry>
		</visual>
		<collision name="6__twist7.6__twist7_collision">
			<origin xyz="0.0 -3.91886975727153e-18 -0.032" rpy="-2.220446049250313e-16 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.035" length="0.064" />
			</geometry>
		</collision>
	</link>
	<link name="13__twist8.13__twist8">
		<inertial>
			<origin xyz="0.0 0.0 -0.04" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="1.4" />
			<inertia ixx="0.004" ixy="0.0" ixz="0.0" iyy="0.0039" iyz="0.0" izz="0.0006" />
		</inertial>
		<visual name="13__twist8.13__twist8_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</visual>
		<collision name="13__twist8.13__twist8_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<box size="0.085 0.115 0.15" />
			</geometry>
		</collision>
	</link>
	<link name="13__twist8.13__twist8.13_distal_connector__twist8.body" />
	<joint name="21__twist1.21_body_1__twist1.21_proximal_connector__twist1" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="1.1" />
		<child link="21__twist1.21_body_1__twist1" />
	</joint>
	<joint name="21__twist1.21_joint_1__twist1" type="revolute">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 -1.5707963267948966" />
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
	<joint name="22.22_body_1.22_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="21__twist1.21_body_3__twist1" />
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
	<joint name="22-1.22_body_1.22_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22.22_body_3" />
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
	<joint name="6.6.6_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="22-1.22_body_3" />
		<child link="6.6" />
	</joint>
	<joint name="23.23_body_1.23_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 -0.064" rpy="0.0 0.0 0.0" />
		<parent link="6.6" />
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
	<joint name="14.14.14_proximal_connector" type="fixed">
		<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="23.23_body_3" />
		<child link="14.14" />
	</joint>
	<joint name="6__twist7.6__twist7.6_proximal_connector__twist7" type="fixed">
		<origin xyz="0.0 0.2 0.0" rpy="3.141592653589793 0.0 0.0" />
		<parent link="14.14" />
		<child link="6__twist7.6__twist7" />
	</joint>
	<joint name="13__twist8.13__twist8.13_proximal_connector__twist8" type="fixed">
		<origin xyz="0.0 0.0 -0.064" rpy="0.0 0.0 3.141592653589793" />
		<parent link="6__twist7.6__twist7" />
		<child link="13__twist8.13__twist8" />
	</joint>
	<joint name="13__twist8.13__twist8.13_distal_connector__twist8" type="fixed">
		<origin xyz="0.0 0.0 -0.24" rpy="3.141592653589793 0.0 3.141592653589793" />
		<parent link="13__twist8.13__twist8" />
		<child link="13__twist8.13__twist8.13_distal_connector__twist8.body" />
	</joint>
</robot>