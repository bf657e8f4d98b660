<robot name="random13">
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
	<link name="J2__twist1.J2_proximal__twist1">
		<inertial>
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2__twist1.J2_proximal__twist1_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2__twist1.J2_proximal__twist1_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -1.5707963267948966" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="J2__twist1.J2_distal__twist1">
		<inertial>
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2__twist1.J2_distal__twist1_visual">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2__twist1.J2_distal__twist1_collision">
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
	<link name="i_30.i_30">
		<inertial>
			<origin xyz="0.0 0.0 -0.15" rpy="3.141592653589793 0.0 0.0" />
			<mass value="0.7916813487046279" />
			<inertia ixx="0.006432410958225102" ixy="0.0" ixz="0.0" iyy="0.006432410958225102" iyz="0.0" izz="0.000989601685880785" />
		</inertial>
		<visual name="i_30.i_30_visual">
			<origin xyz="0.0 0.0 -0.15" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.3" />
			</geometry>
		</visual>
		<collision name="i_30.i_30_collision">
			<origin xyz="0.0 0.0 -0.15" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.3" />
			</geometry>
		</collision>
	</link>
	<link name="eef__twist4.EEF__twist4">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="eef__twist4.EEF__twist4_visual">
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<sphere radius="0.016" />
			</geometry>
		</visual>
		<collision name="eef__twist4.EEF__twist4_collision">
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<sphere radius="0.016" />
			</geometry>
		</collision>
	</link>
	<link name="eef__twist4.EEF__twist4.end-effector__twist4.body" />
	<joint name="J2__twist1.J2_proximal__twist1.J2_proximal__twist1" type="fixed">
		<origin xyz="0.05 0.0 0.05" rpy="0.0 -1.5707963267948966 0.0" />
		<parent link="base.base" />
		<child link="J2__twist1.J2_proximal__twist1" />
	</joint>
	<joint name="J2__twist1.Revolute__twist1" type="revolute">
		<origin xyz="0.0 0.0 -0.15" rpy="1.5707963267948966 -1.5707963267948966 0.0" />
		<parent link="J2__twist1.J2_proximal__twist1" />
		<child link="J2__twist1.J2_distal__twist1" />
		<axis xyz="0 0 1" />
		<dynamics damping="0.0" friction="0.0" />
		<limit lower="-3.141592653589793" upper="3.141592653589793" effort="1000.0" velocity="10.0" />
	</joint>
	<joint name="l_15.l_15.8-0" type="fixed">
		<origin xyz="0.0 0.0 0.15" rpy="3.141592653589793 0.0 0.0" />
		<parent link="J2__twist1.J2_distal__twist1" />
		<child link="l_15.l_15" />
	</joint>
	<joint name="i_30.i_30.8-0" type="fixed">
		<origin xyz="0.15 0.0 -0.1" rpy="0.0 -1.5707963267948966 0.0" />
		<parent link="l_15.l_15" />
		<child link="i_30.i_30" />
	</joint>
	<joint name="eef__twist4.EEF__twist4.robot2eef__twist4" type="fixed">
		<origin xyz="0.0 0.0 -0.3" rpy="0.0 0.0 0.0" />
		<parent link="i_30.i_30" />
		<child link="eef__twist4.EEF__twist4" />
	</joint>
	<joint name="eef__twist4.EEF__twist4.end-effector__twist4" type="fixed">
		<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 3.141592653589793" />
		<parent link="eef__twist4.EEF__twist4" />
		<child link="eef__twist4.EEF__twist4.end-effector__twist4.body" />
	</joint>
</robot>