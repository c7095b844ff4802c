<?xml version="1.0"?>
<!-- PR2 from primitives: joint axes, offsets and limits of the public PR2 description (see shared design notes, section 5). -->
<robot name="pr2">
  <link name="base_footprint">
    <inertial><origin xyz="0 0 0"/><mass value="0.01"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>
  <link name="base_link">
    <inertial><origin xyz="0 0 0.1"/><mass value="116.0"/><inertia ixx="5.6" ixy="0" ixz="0" iyy="5.6" iyz="0" izz="8.2"/></inertial>
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.65 0.65 0.3"/></geometry></visual>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.65 0.65 0.3"/></geometry></collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <link name="torso_lift_link">
    <inertial><origin xyz="0 0 0"/><mass value="36.0"/><inertia ixx="2.8" ixy="0" ixz="0" iyy="2.1" iyz="0" izz="1.0"/></inertial>
    <visual><origin xyz="-0.05 0 -0.1" rpy="0 0 0"/><geometry><box size="0.3 0.62 0.8"/></geometry></visual>
    <collision><origin xyz="-0.05 0 -0.1" rpy="0 0 0"/><geometry><box size="0.3 0.62 0.8"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/><child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.7397" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.33" effort="10000" velocity="0.013"/>
  </joint>
  <link name="head_pan_link">
    <inertial><origin xyz="0 0 0"/><mass value="6.3"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0 0 0.0" rpy="0 0 0"/><geometry><box size="0.12 0.2 0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.0" rpy="0 0 0"/><geometry><box size="0.12 0.2 0.1"/></geometry></collision>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="head_pan_link"/>
    <origin xyz="-0.01707 0 0.38145" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.007" upper="3.007" effort="6" velocity="6"/>
  </joint>
  <link name="head_tilt_link">
    <inertial><origin xyz="0 0 0"/><mass value="4.5"/><inertia ixx="0.03" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0.0 0 0.1" rpy="0 0 0"/><geometry><box size="0.2 0.32 0.12"/></geometry></visual>
    <collision><origin xyz="0.0 0 0.1" rpy="0 0 0"/><geometry><box size="0.2 0.32 0.12"/></geometry></collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/><child link="head_tilt_link"/>
    <origin xyz="0.068 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4712" upper="1.3963" effort="100" velocity="5"/>
  </joint>
  <link name="head_camera_frame">
    <inertial><origin xyz="0 0 0"/><mass value="0.2"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.28 0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.28 0.04"/></geometry></collision>
  </link>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head_tilt_link"/><child link="head_camera_frame"/>
    <origin xyz="-0.147 0.0125 0.292" rpy="0 0 0"/>
  </joint>
  <link name="l_shoulder_pan_link">
    <inertial><origin xyz="0 0 0"/><mass value="25.8"/><inertia ixx="0.87" ixy="0" ixz="0" iyy="0.87" iyz="0" izz="0.3"/></inertial>
    <visual><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.1" length="0.25"/></geometry></visual>
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.1" length="0.25"/></geometry></collision>
  </link>
  <joint name="l_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="l_shoulder_pan_link"/>
    <origin xyz="0 0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7146" upper="2.2854" effort="30" velocity="2.088"/>
  </joint>
  <link name="l_shoulder_lift_link">
    <inertial><origin xyz="0 0 0"/><mass value="2.75"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="l_shoulder_lift_joint" type="revolute">
    <parent link="l_shoulder_pan_link"/><child link="l_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="l_upper_arm_roll_link">
    <inertial><origin xyz="0.2 0 0"/><mass value="6.1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.09"/></inertial>
    <visual><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.4"/></geometry></visual>
    <collision><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.4"/></geometry></collision>
  </link>
  <joint name="l_upper_arm_roll_joint" type="revolute">
    <parent link="l_shoulder_lift_link"/><child link="l_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="3.9" effort="30" velocity="3.27"/>
  </joint>
  <link name="l_elbow_flex_link">
    <inertial><origin xyz="0 0 0"/><mass value="1.9"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="l_elbow_flex_joint" type="revolute">
    <parent link="l_upper_arm_roll_link"/><child link="l_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" effort="30" velocity="3.3"/>
  </joint>
  <link name="l_forearm_roll_link">
    <inertial><origin xyz="0.16 0 0"/><mass value="2.7"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.32"/></geometry></visual>
    <collision><origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.32"/></geometry></collision>
  </link>
  <joint name="l_forearm_roll_joint" type="continuous">
    <parent link="l_elbow_flex_link"/><child link="l_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <link name="l_wrist_flex_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="l_wrist_flex_joint" type="revolute">
    <parent link="l_forearm_roll_link"/><child link="l_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="3.078"/>
  </joint>
  <link name="l_wrist_roll_link">
    <inertial><origin xyz="0.06 0 0"/><mass value="0.7"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.09 0.05"/></geometry></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.09 0.05"/></geometry></collision>
  </link>
  <joint name="l_wrist_roll_joint" type="continuous">
    <parent link="l_wrist_flex_link"/><child link="l_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <link name="l_gripper_l_finger_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
    <visual><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></visual>
    <collision><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></collision>
  </link>
  <joint name="l_gripper_l_finger_joint" type="prismatic">
    <parent link="l_wrist_roll_link"/><child link="l_gripper_l_finger_link"/>
    <origin xyz="0.11 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.2"/>
  </joint>
  <link name="l_gripper_r_finger_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
    <visual><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></visual>
    <collision><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></collision>
  </link>
  <joint name="l_gripper_r_finger_joint" type="prismatic">
    <parent link="l_wrist_roll_link"/><child link="l_gripper_r_finger_link"/>
    <origin xyz="0.11 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.2"/>
  </joint>
  <link name="l_gripper_tool_frame">
    <inertial><origin xyz="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_gripper_tool_joint" type="fixed">
    <parent link="l_wrist_roll_link"/><child link="l_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder_pan_link">
    <inertial><origin xyz="0 0 0"/><mass value="25.8"/><inertia ixx="0.87" ixy="0" ixz="0" iyy="0.87" iyz="0" izz="0.3"/></inertial>
    <visual><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.1" length="0.25"/></geometry></visual>
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.1" length="0.25"/></geometry></collision>
  </link>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="r_shoulder_pan_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.2854" upper="0.7146" effort="30" velocity="2.088"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <inertial><origin xyz="0 0 0"/><mass value="2.75"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/><child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="r_upper_arm_roll_link">
    <inertial><origin xyz="0.2 0 0"/><mass value="6.1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.09"/></inertial>
    <visual><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.4"/></geometry></visual>
    <collision><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.06" length="0.4"/></geometry></collision>
  </link>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/><child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="3.27"/>
  </joint>
  <link name="r_elbow_flex_link">
    <inertial><origin xyz="0 0 0"/><mass value="1.9"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_roll_link"/><child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" effort="30" velocity="3.3"/>
  </joint>
  <link name="r_forearm_roll_link">
    <inertial><origin xyz="0.16 0 0"/><mass value="2.7"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
    <visual><origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.32"/></geometry></visual>
    <collision><origin xyz="0.16 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.05" length="0.32"/></geometry></collision>
  </link>
  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/><child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <link name="r_wrist_flex_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_roll_link"/><child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="3.078"/>
  </joint>
  <link name="r_wrist_roll_link">
    <inertial><origin xyz="0.06 0 0"/><mass value="0.7"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.09 0.05"/></geometry></visual>
    <collision><origin xyz="0.06 0 0" rpy="0 0 0"/><geometry><box size="0.1 0.09 0.05"/></geometry></collision>
  </link>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/><child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <link name="r_gripper_l_finger_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
    <visual><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></visual>
    <collision><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></collision>
  </link>
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <parent link="r_wrist_roll_link"/><child link="r_gripper_l_finger_link"/>
    <origin xyz="0.11 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.2"/>
  </joint>
  <link name="r_gripper_r_finger_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.17"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
    <visual><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></visual>
    <collision><origin xyz="0.035 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.01 0.03"/></geometry></collision>
  </link>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <parent link="r_wrist_roll_link"/><child link="r_gripper_r_finger_link"/>
    <origin xyz="0.11 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.045" effort="1000" velocity="0.2"/>
  </joint>
  <link name="r_gripper_tool_frame">
    <inertial><origin xyz="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_wrist_roll_link"/><child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
</robot>
