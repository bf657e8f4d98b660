<robot name="random01">
	<link name="base.base">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="base.base_visual">
			<origin xyz="0.0 0.0 0.05" rpy="0.0 0.0 0.0" />
			<geometry>
				<box size="0.1 0.1 0.1" />
			</geometry>
		</visual>
		<collision name="base.base_collision">
			<origin xyz="0.0 0.0 0.05" rpy="0.0 0.0 0.0" />
			<geometry>
				<box size="0.1 0.1 0.1" />
			</geometry>
		</collision>
	</link>
	<link name="J2.J2_proximal">
		<inertial>
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2.J2_proximal_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2.J2_proximal_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="J2.J2_distal">
		<inertial>
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2.J2_distal_visual">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2.J2_distal_collision">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="J2-1.J2_proximal">
		<inertial>
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2-1.J2_proximal_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2-1.J2_proximal_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="J2-1.J2_distal">
		<inertial>
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2-1.J2_distal_visual">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2-1.J2_distal_collision">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="l_15.l_15">
		<inertial>
			<origin xyz="0.045 0.0 -0.08000000000000002" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.6597344572538566" />
			<inertia ixx="0.0012754866173574563" ixy="0.0" ixz="-0.0005937610115284712" iyy="0.0026609289775905553" iyz="0.0" izz="0.0022101104318004196" />
		</inertial>
		<visual name="l_15.l_15_visual">
			<origin xyz="0.0 0.0 -0.05" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.1" />
			</geometry>
		</visual>
		<collision name="l_15.l_15_collision">
			<origin xyz="0.0 0.0 -0.05" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.1" />
			</geometry>
		</collision>
	</link>
	<link name="J2-2.J2_proximal">
		<inertial>
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2-2.J2_proximal_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2-2.J2_proximal_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="J2-2.J2_distal">
		<inertial>
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2-2.J2_distal_visual">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2-2.J2_distal_collision">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="eef.EEF">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="eef.EEF_visual">
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<sphere radius="0.016" />
			</geometry>
		</visual>
		<collision name="eef.EEF_collision">
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<sphere radius="0.016" />
			</geometry>
		</collision>
	</link>
	<link name="eef.EEF.end-effector.body" />
	<joint name="J2.J2_proximal.J2_proximal" type="fixed">
		<origin xyz="0.05 0.0 0.05" rpy="0.0 -1.5707963267948966 0.0" />
		<parent link="base.base" />
		<child link="J2.J2_proximal" />
	</joint>
	<joint name="J2.Revolute" type="revolute">
		<origin xyz="0.0 0.0 -0.15" rpy="3.141592653589793 -1.5707963267948966 0.0" />
		<parent link="J2.J2_proximal" />
		<child link="J2.J2_distal" />
		<axis xyz="0 0 1" />
		<dynamics damping="0.0" friction="0.0" />
		<limit lower="-3.141592653589793" upper="3.141592653589793" effort="1000.0" velocity="10.0" />
	</joint>
	<joint name="J2-1.J2_proximal.J2_proximal" type="fixed">
		<origin xyz="0.0 0.0 0.15" rpy="3.141592653589793 0.0 0.0" />
		<parent link="J2.J2_distal" />
		<child link="J2-1.J2_proximal" />
	</joint>
	<joint name="J2-1.Revolute" type="revolute">
		<origin xyz="0.0 0.0 -0.15" rpy="3.141592653589793 -1.5707963267948966 0.0" />
		<parent link="J2-1.J2_proximal" />
		<child link="J2-1.J2_distal" />
		<axis xyz="0 0 1" />
		<dynamics damping="0.0" friction="0.0" />
		<limit lower="-3.141592653589793" upper="3.141592653589793" effort="1000.0" velocity="10.0" />
	</joint>
	<joint name="l_15.l_15.8-0" type="fixed">
		<origin xyz="0.0 0.0 0.15" rpy="3.141592653589793 0.0 0.0" />
		<parent link="J2-1.J2_distal" />
		<child link="l_15.l_15" />
	</joint>
	<joint name="J2-2.J2_proximal.J2_proximal" type="fixed">
		<origin xyz="0.15 0.0 -0.1" rpy="0.0 -1.5707963267948966 0.0" />
		<parent link="l_15.l_15" />
		<child link="J2-2.J2_proximal" />
	</joint>
	<joint name="J2-2.Revolute" type="revolute">
		<origin xyz="0.0 0.0 -0.15" rpy="3.141592653589793 -1.5707963267948966 0.0" />
		<parent link="J2-2.J2_proximal" />
		<child link="J2-2.J2_distal" />
		<axis xyz="0 0 1" />
		<dynamics damping="0.0" friction="0.0" />
		<limit lower="-3.141592653589793" upper="3.141592653589793" effort="1000.0" velocity="10.0" />
	</joint>
	<joint name="eef.EEF.robot2eef" type="fixed">
		<origin xyz="0.0 0.0 0.15" rpy="3.141592653589793 0.0 0.0" />
		<parent link="J2-2.J2_distal" />
		<child link="eef.EEF" />
	</joint>
	<joint name="eef.EEF.end-effector" type="fixed">
		<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 0.0" />
		<parent link="eef.EEF" />
		<child link="eef.EEF.end-effector.body" />
	</joint>
</robot>