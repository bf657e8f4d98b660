<robot name="random06">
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
	<link name="i_45.i_45">
		<inertial>
			<origin xyz="0.0 0.0 -0.225" rpy="3.141592653589793 0.0 0.0" />
			<mass value="1.1875220230569419" />
			<inertia ixx="0.020781635403496486" ixy="0.0" ixz="0.0" iyy="0.020781635403496486" iyz="0.0" izz="0.0014844025288211773" />
		</inertial>
		<visual name="i_45.i_45_visual">
			<origin xyz="0.0 0.0 -0.225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.45" />
			</geometry>
		</visual>
		<collision name="i_45.i_45_collision">
			<origin xyz="0.0 0.0 -0.225" rpy="3.141592653589793 0.0 0.0" />
			<geometry>
				<cylinder radius="0.04" length="0.45" />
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
	<joint name="i_45.i_45.8-0" type="fixed">
		<origin xyz="0.05 0.0 0.05" rpy="0.0 -1.5707963267948966 0.0" />
		<parent link="base.base" />
		<child link="i_45.i_45" />
	</joint>
	<joint name="i_30.i_30.8-0" type="fixed">
		<origin xyz="0.0 0.0 -0.45" rpy="0.0 0.0 0.0" />
		<parent link="i_45.i_45" />
		<child link="i_30.i_30" />
	</joint>
	<joint name="J2.J2_proximal.J2_proximal" type="fixed">
		<origin xyz="0.0 0.0 -0.3" rpy="0.0 0.0 0.0" />
		<parent link="i_30.i_30" />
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
	<joint name="eef.EEF.robot2eef" type="fixed">
		<origin xyz="0.0 0.0 0.15" rpy="3.141592653589793 0.0 0.0" />
		<parent link="J2.J2_distal" />
		<child link="eef.EEF" />
	</joint>
	<joint name="eef.EEF.end-effector" type="fixed">
		<origin xyz="0.0 0.0 -0.04" rpy="3.141592653589793 0.0 0.0" />
		<parent link="eef.EEF" />
		<child link="eef.EEF.end-effector.body" />
	</joint>
</robot>