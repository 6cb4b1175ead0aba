<?xml version='1.0' encoding='utf-8'?>
<robot name="stick_insect">
  <link name="body">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="0.0008724"/>
      <inertia ixx="2.72625e-09" ixy="0.0" ixz="0.0" iyy="3.782399249999999e-07" iyz="0.0" izz="3.782399249999999e-07"/>
    </inertial>
    <visual name="body_visual">
      <geometry>
        <cylinder radius="0.0025" length="0.072"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="body_colour">
        <color rgba="0.45 0.55 0.25 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L1_coxa">
    <inertial>
      <origin xyz="0.00085 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="3.3e-06"/>
      <inertia ixx="9.281250000000001e-13" ixy="0.0" ixz="0.0" iyy="1.2588125e-12" iyz="0.0" izz="1.2588125e-12"/>
    </inertial>
    <visual name="L1_coxa_visual">
      <geometry>
        <cylinder radius="0.00075" length="0.0017"/>
      </geometry>
      <origin xyz="0.00085 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L1_coxa_colour">
        <color rgba="0.55 0.45 0.25 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L1_femur">
    <inertial>
      <origin xyz="0.00615 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.1e-06"/>
      <inertia ixx="1.1375e-12" ixy="0.0" ixz="0.0" iyy="1.1529699999999998e-10" iyz="0.0" izz="1.1529699999999998e-10"/>
    </inertial>
    <visual name="L1_femur_visual">
      <geometry>
        <cylinder radius="0.0005" length="0.0123"/>
      </geometry>
      <origin xyz="0.00615 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L1_femur_colour">
        <color rgba="0.4 0.5 0.2 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L1_tibia">
    <inertial>
      <origin xyz="0.0058 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="2.2e-06"/>
      <inertia ixx="6.875e-14" ixy="0.0" ixz="0.0" iyy="2.4703708333333334e-11" iyz="0.0" izz="2.4703708333333334e-11"/>
    </inertial>
    <visual name="L1_tibia_visual">
      <geometry>
        <cylinder radius="0.00025" length="0.0116"/>
      </geometry>
      <origin xyz="0.0058 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L1_tibia_colour">
        <color rgba="0.3 0.4 0.15 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L1_foot"/>
  <link name="L2_coxa">
    <inertial>
      <origin xyz="0.00085 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="3.3e-06"/>
      <inertia ixx="9.281250000000001e-13" ixy="0.0" ixz="0.0" iyy="1.2588125e-12" iyz="0.0" izz="1.2588125e-12"/>
    </inertial>
    <visual name="L2_coxa_visual">
      <geometry>
        <cylinder radius="0.00075" length="0.0017"/>
      </geometry>
      <origin xyz="0.00085 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L2_coxa_colour">
        <color rgba="0.55 0.45 0.25 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L2_femur">
    <inertial>
      <origin xyz="0.00615 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.1e-06"/>
      <inertia ixx="1.1375e-12" ixy="0.0" ixz="0.0" iyy="1.1529699999999998e-10" iyz="0.0" izz="1.1529699999999998e-10"/>
    </inertial>
    <visual name="L2_femur_visual">
      <geometry>
        <cylinder radius="0.0005" length="0.0123"/>
      </geometry>
      <origin xyz="0.00615 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L2_femur_colour">
        <color rgba="0.4 0.5 0.2 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L2_tibia">
    <inertial>
      <origin xyz="0.0058 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="2.2e-06"/>
      <inertia ixx="6.875e-14" ixy="0.0" ixz="0.0" iyy="2.4703708333333334e-11" iyz="0.0" izz="2.4703708333333334e-11"/>
    </inertial>
    <visual name="L2_tibia_visual">
      <geometry>
        <cylinder radius="0.00025" length="0.0116"/>
      </geometry>
      <origin xyz="0.0058 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L2_tibia_colour">
        <color rgba="0.3 0.4 0.15 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L2_foot"/>
  <link name="L3_coxa">
    <inertial>
      <origin xyz="0.00085 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="3.3e-06"/>
      <inertia ixx="9.281250000000001e-13" ixy="0.0" ixz="0.0" iyy="1.2588125e-12" iyz="0.0" izz="1.2588125e-12"/>
    </inertial>
    <visual name="L3_coxa_visual">
      <geometry>
        <cylinder radius="0.00075" length="0.0017"/>
      </geometry>
      <origin xyz="0.00085 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L3_coxa_colour">
        <color rgba="0.55 0.45 0.25 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L3_femur">
    <inertial>
      <origin xyz="0.00615 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.1e-06"/>
      <inertia ixx="1.1375e-12" ixy="0.0" ixz="0.0" iyy="1.1529699999999998e-10" iyz="0.0" izz="1.1529699999999998e-10"/>
    </inertial>
    <visual name="L3_femur_visual">
      <geometry>
        <cylinder radius="0.0005" length="0.0123"/>
      </geometry>
      <origin xyz="0.00615 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L3_femur_colour">
        <color rgba="0.4 0.5 0.2 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L3_tibia">
    <inertial>
      <origin xyz="0.0058 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="2.2e-06"/>
      <inertia ixx="6.875e-14" ixy="0.0" ixz="0.0" iyy="2.4703708333333334e-11" iyz="0.0" izz="2.4703708333333334e-11"/>
    </inertial>
    <visual name="L3_tibia_visual">
      <geometry>
        <cylinder radius="0.00025" length="0.0116"/>
      </geometry>
      <origin xyz="0.0058 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="L3_tibia_colour">
        <color rgba="0.3 0.4 0.15 1.0"/>
      </material>
    </visual>
  </link>
  <link name="L3_foot"/>
  <link name="R1_coxa">
    <inertial>
      <origin xyz="0.00085 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="3.3e-06"/>
      <inertia ixx="9.281250000000001e-13" ixy="0.0" ixz="0.0" iyy="1.2588125e-12" iyz="0.0" izz="1.2588125e-12"/>
    </inertial>
    <visual name="R1_coxa_visual">
      <geometry>
        <cylinder radius="0.00075" length="0.0017"/>
      </geometry>
      <origin xyz="0.00085 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R1_coxa_colour">
        <color rgba="0.55 0.45 0.25 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R1_femur">
    <inertial>
      <origin xyz="0.00615 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.1e-06"/>
      <inertia ixx="1.1375e-12" ixy="0.0" ixz="0.0" iyy="1.1529699999999998e-10" iyz="0.0" izz="1.1529699999999998e-10"/>
    </inertial>
    <visual name="R1_femur_visual">
      <geometry>
        <cylinder radius="0.0005" length="0.0123"/>
      </geometry>
      <origin xyz="0.00615 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R1_femur_colour">
        <color rgba="0.4 0.5 0.2 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R1_tibia">
    <inertial>
      <origin xyz="0.0058 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="2.2e-06"/>
      <inertia ixx="6.875e-14" ixy="0.0" ixz="0.0" iyy="2.4703708333333334e-11" iyz="0.0" izz="2.4703708333333334e-11"/>
    </inertial>
    <visual name="R1_tibia_visual">
      <geometry>
        <cylinder radius="0.00025" length="0.0116"/>
      </geometry>
      <origin xyz="0.0058 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R1_tibia_colour">
        <color rgba="0.3 0.4 0.15 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R1_foot"/>
  <link name="R2_coxa">
    <inertial>
      <origin xyz="0.00085 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="3.3e-06"/>
      <inertia ixx="9.281250000000001e-13" ixy="0.0" ixz="0.0" iyy="1.2588125e-12" iyz="0.0" izz="1.2588125e-12"/>
    </inertial>
    <visual name="R2_coxa_visual">
      <geometry>
        <cylinder radius="0.00075" length="0.0017"/>
      </geometry>
      <origin xyz="0.00085 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R2_coxa_colour">
        <color rgba="0.55 0.45 0.25 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R2_femur">
    <inertial>
      <origin xyz="0.00615 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.1e-06"/>
      <inertia ixx="1.1375e-12" ixy="0.0" ixz="0.0" iyy="1.1529699999999998e-10" iyz="0.0" izz="1.1529699999999998e-10"/>
    </inertial>
    <visual name="R2_femur_visual">
      <geometry>
        <cylinder radius="0.0005" length="0.0123"/>
      </geometry>
      <origin xyz="0.00615 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R2_femur_colour">
        <color rgba="0.4 0.5 0.2 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R2_tibia">
    <inertial>
      <origin xyz="0.0058 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="2.2e-06"/>
      <inertia ixx="6.875e-14" ixy="0.0" ixz="0.0" iyy="2.4703708333333334e-11" iyz="0.0" izz="2.4703708333333334e-11"/>
    </inertial>
    <visual name="R2_tibia_visual">
      <geometry>
        <cylinder radius="0.00025" length="0.0116"/>
      </geometry>
      <origin xyz="0.0058 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R2_tibia_colour">
        <color rgba="0.3 0.4 0.15 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R2_foot"/>
  <link name="R3_coxa">
    <inertial>
      <origin xyz="0.00085 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="3.3e-06"/>
      <inertia ixx="9.281250000000001e-13" ixy="0.0" ixz="0.0" iyy="1.2588125e-12" iyz="0.0" izz="1.2588125e-12"/>
    </inertial>
    <visual name="R3_coxa_visual">
      <geometry>
        <cylinder radius="0.00075" length="0.0017"/>
      </geometry>
      <origin xyz="0.00085 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R3_coxa_colour">
        <color rgba="0.55 0.45 0.25 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R3_femur">
    <inertial>
      <origin xyz="0.00615 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="9.1e-06"/>
      <inertia ixx="1.1375e-12" ixy="0.0" ixz="0.0" iyy="1.1529699999999998e-10" iyz="0.0" izz="1.1529699999999998e-10"/>
    </inertial>
    <visual name="R3_femur_visual">
      <geometry>
        <cylinder radius="0.0005" length="0.0123"/>
      </geometry>
      <origin xyz="0.00615 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R3_femur_colour">
        <color rgba="0.4 0.5 0.2 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R3_tibia">
    <inertial>
      <origin xyz="0.0058 0.0 0.0" rpy="0.0 -0.0 0.0"/>
      <mass value="2.2e-06"/>
      <inertia ixx="6.875e-14" ixy="0.0" ixz="0.0" iyy="2.4703708333333334e-11" iyz="0.0" izz="2.4703708333333334e-11"/>
    </inertial>
    <visual name="R3_tibia_visual">
      <geometry>
        <cylinder radius="0.00025" length="0.0116"/>
      </geometry>
      <origin xyz="0.0058 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
      <material name="R3_tibia_colour">
        <color rgba="0.3 0.4 0.15 1.0"/>
      </material>
    </visual>
  </link>
  <link name="R3_foot"/>
  <joint name="L1_joint1" type="revolute">
    <parent link="body"/>
    <child link="L1_coxa"/>
    <origin xyz="0.017 0.0025 0.0" rpy="0.0 0.3490658503988659 1.5707963267948966"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-1.0471975511965976" upper="1.0471975511965976"/>
  </joint>
  <joint name="L1_joint2" type="revolute">
    <parent link="L1_coxa"/>
    <child link="L1_femur"/>
    <origin xyz="0.0017 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-0.5235987755982988" upper="1.5707963267948966"/>
  </joint>
  <joint name="L1_joint3" type="revolute">
    <parent link="L1_femur"/>
    <child link="L1_tibia"/>
    <origin xyz="0.0123 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="0.17453292519943295" upper="2.9670597283903604"/>
  </joint>
  <joint name="L1_foot_joint" type="fixed">
    <parent link="L1_tibia"/>
    <child link="L1_foot"/>
    <origin xyz="0.0116 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="L2_joint1" type="revolute">
    <parent link="body"/>
    <child link="L2_coxa"/>
    <origin xyz="0.003 0.0025 0.0" rpy="0.0 0.3490658503988659 1.5707963267948966"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-1.0471975511965976" upper="1.0471975511965976"/>
  </joint>
  <joint name="L2_joint2" type="revolute">
    <parent link="L2_coxa"/>
    <child link="L2_femur"/>
    <origin xyz="0.0017 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-0.5235987755982988" upper="1.5707963267948966"/>
  </joint>
  <joint name="L2_joint3" type="revolute">
    <parent link="L2_femur"/>
    <child link="L2_tibia"/>
    <origin xyz="0.0123 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="0.17453292519943295" upper="2.9670597283903604"/>
  </joint>
  <joint name="L2_foot_joint" type="fixed">
    <parent link="L2_tibia"/>
    <child link="L2_foot"/>
    <origin xyz="0.0116 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="L3_joint1" type="revolute">
    <parent link="body"/>
    <child link="L3_coxa"/>
    <origin xyz="-0.011 0.0025 0.0" rpy="0.0 0.3490658503988659 1.5707963267948966"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-1.0471975511965976" upper="1.0471975511965976"/>
  </joint>
  <joint name="L3_joint2" type="revolute">
    <parent link="L3_coxa"/>
    <child link="L3_femur"/>
    <origin xyz="0.0017 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-0.5235987755982988" upper="1.5707963267948966"/>
  </joint>
  <joint name="L3_joint3" type="revolute">
    <parent link="L3_femur"/>
    <child link="L3_tibia"/>
    <origin xyz="0.0123 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="0.17453292519943295" upper="2.9670597283903604"/>
  </joint>
  <joint name="L3_foot_joint" type="fixed">
    <parent link="L3_tibia"/>
    <child link="L3_foot"/>
    <origin xyz="0.0116 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="R1_joint1" type="revolute">
    <parent link="body"/>
    <child link="R1_coxa"/>
    <origin xyz="0.017 -0.0025 0.0" rpy="0.0 0.3490658503988659 -1.5707963267948966"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-1.0471975511965976" upper="1.0471975511965976"/>
  </joint>
  <joint name="R1_joint2" type="revolute">
    <parent link="R1_coxa"/>
    <child link="R1_femur"/>
    <origin xyz="0.0017 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-0.5235987755982988" upper="1.5707963267948966"/>
  </joint>
  <joint name="R1_joint3" type="revolute">
    <parent link="R1_femur"/>
    <child link="R1_tibia"/>
    <origin xyz="0.0123 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="0.17453292519943295" upper="2.9670597283903604"/>
  </joint>
  <joint name="R1_foot_joint" type="fixed">
    <parent link="R1_tibia"/>
    <child link="R1_foot"/>
    <origin xyz="0.0116 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="R2_joint1" type="revolute">
    <parent link="body"/>
    <child link="R2_coxa"/>
    <origin xyz="0.003 -0.0025 0.0" rpy="0.0 0.3490658503988659 -1.5707963267948966"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-1.0471975511965976" upper="1.0471975511965976"/>
  </joint>
  <joint name="R2_joint2" type="revolute">
    <parent link="R2_coxa"/>
    <child link="R2_femur"/>
    <origin xyz="0.0017 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-0.5235987755982988" upper="1.5707963267948966"/>
  </joint>
  <joint name="R2_joint3" type="revolute">
    <parent link="R2_femur"/>
    <child link="R2_tibia"/>
    <origin xyz="0.0123 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="0.17453292519943295" upper="2.9670597283903604"/>
  </joint>
  <joint name="R2_foot_joint" type="fixed">
    <parent link="R2_tibia"/>
    <child link="R2_foot"/>
    <origin xyz="0.0116 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
  <joint name="R3_joint1" type="revolute">
    <parent link="body"/>
    <child link="R3_coxa"/>
    <origin xyz="-0.011 -0.0025 0.0" rpy="0.0 0.3490658503988659 -1.5707963267948966"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-1.0471975511965976" upper="1.0471975511965976"/>
  </joint>
  <joint name="R3_joint2" type="revolute">
    <parent link="R3_coxa"/>
    <child link="R3_femur"/>
    <origin xyz="0.0017 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="1.0" velocity="100.0" lower="-0.5235987755982988" upper="1.5707963267948966"/>
  </joint>
  <joint name="R3_joint3" type="revolute">
    <parent link="R3_femur"/>
    <child link="R3_tibia"/>
    <origin xyz="0.0123 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 -1.0"/>
    <limit effort="1.0" velocity="100.0" lower="0.17453292519943295" upper="2.9670597283903604"/>
  </joint>
  <joint name="R3_foot_joint" type="fixed">
    <parent link="R3_tibia"/>
    <child link="R3_foot"/>
    <origin xyz="0.0116 0.0 0.0" rpy="0.0 -0.0 0.0"/>
  </joint>
</robot>
