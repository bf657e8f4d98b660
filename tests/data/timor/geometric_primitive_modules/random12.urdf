<robot name="random12">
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
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -0.7853981633974498" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2__twist1.J2_proximal__twist1_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -0.7853981633974498" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2__twist1.J2_proximal__twist1_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 -0.7853981633974498" />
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
	<link name="J2__twist2.J2_proximal__twist2">
		<inertial>
			<origin xyz="0.0 0.0 -0.075" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2__twist2.J2_proximal__twist2_visual">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2__twist2.J2_proximal__twist2_collision">
			<origin xyz="0.0 0.0 -0.075" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="J2__twist2.J2_distal__twist2">
		<inertial>
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<mass value="0.39584067435231396" />
			<inertia ixx="0.0009896016858807848" ixy="0.0" ixz="0.0" iyy="0.0009896016858807848" iyz="0.0" izz="0.0004948008429403925" />
		</inertial>
		<visual name="J2__twist2.J2_distal__twist2_visual">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</visual>
		<collision name="J2__twist2.J2_distal__twist2_collision">
			<origin xyz="0.0 0.0 0.075" rpy="0.0 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.15" />
			</geometry>
		</collision>
	</link>
	<link name="eef__twist3.EEF__twist3">
		<inertial>
			<origin xyz="0.0 0.0 0.0" rpy="-3.141592653589793 0.0 -3.141592653589793" />
			<mass value="0.0" />
			<inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
		</inertial>
		<visual name="eef__twist3.EEF__twist3_visual">
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<sphere radius="0.016" />
			</geometry>
		</visual>
		<collision name="eef__twist3.EEF__twist3_collision">
			<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 3.141592653589793" />
			<geometry>
				<sphere radius="0.016" />
			</geometry>
		</collision>
	</link>
	<link name="eef__twist3.EEF__twist3.end-effector__twist3.body" />
	<joint name="J2__twist1.J2_proximal__twist1.J2_proximal__twist1" type="fixed">
		<origin xyz="0.05 0.0 0.05" rpy="0.0 -1.5707963267948966 0.0" />
		<parent link="base.base" />
		<child link="J2__twist1.J2_proximal__twist1" />
	</joint>
	<joint name="J2__twist1.Revolute__twist1" type="revolute">
		<origin xyz="0.0 0.0 -0.15" rpy="2.3561944901923435 -1.5707963267948966 0.0" />
		<parent link="J2__twist1.J2_proximal__twist1" />
		<child link="J2__twist1.J2_distal__twist1" />
		<axis xyz="0 0 1" />
		<dynamics damping="0.0" friction="0.0" />
		<limit lower="-3.141592653589793" upper="3.141592653589793" effort="1000.0" velocity="10.0" />
	</joint>
	<joint name="J2__twist2.J2_proximal__twist2.J2_proximal__twist2" type="fixed">
		<origin xyz="0.0 0.0 0.15" rpy="3.141592653589793 0.0 0.0" />
		<parent link="J2__twist1.J2_distal__twist1" />
		<child link="J2__twist2.J2_proximal__twist2" />
	</joint>
	<joint name="J2__twist2.Revolute__twist2" type="revolute">
		<origin xyz="0.0 0.0 -0.15" rpy="0.0 -1.5707963267948966 0.0" />
		<parent link="J2__twist2.J2_proximal__twist2" />
		<child link="J2__twist2.J2_distal__twist2" />
		<axis xyz="0 0 1" />
		<dynamics damping="0.0" friction="0.0" />
		<limit lower="-3.141592653589793" upper="3.141592653589793" effort="1000.0" velocity="10.0" />
	</joint>
	<joint name="eef__twist3.EEF__twist3.robot2eef__twist3" type="fixed">
		<origin xyz="0.0 0.0 0.15" rpy="3.141592653589793 0.0 0.0" />
		<parent link="J2__twist2.J2_distal__twist2" />
		<child link="eef__twist3.EEF__twist3" />
	</joint>
	<joint name="eef__twist3.EEF__twist3.end-effector__twist3" type="fixed">
		<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 3.141592653589793" />
		<parent link="eef__twist3.EEF__twist3" />
		<child link="eef__twist3.EEF__twist3.end-effector__twist3.body" />
	</joint>
</robot>