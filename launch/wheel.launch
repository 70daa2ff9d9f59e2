<!-- The single-wheel test bed on a DEM soil bin: terrain_node (the bed) and wheel_contact_node
     (the rig in Bullet), two processes exchanging regolith/BodyStates and regolith/BodyLoads every
     coupling period, or one process (in_process:=true, wheel_terrain_in_process_node) where the
     wheel's co-simulation calls the terrain's coupling directly. Simulated time is on /clock.
     roslaunch regolith wheel.launch slip:=0.3 load:=20 gravity:=moon rviz:=true
     rosservice call /wheel_contact_node/run_to_steady_state "{slip: 0.5, angular_velocity_rad_s: 0,
                                                               max_time_s: 0, window_s: 0}"
     Every parameter is documented in config/ros/wheel.yaml and config/ros/terrain.yaml. -->
<launch>
  <arg name="slip" default="0.2"/>             <!-- 1 - v / (omega r) -->
  <arg name="load" default="0"/>               <!-- N the ground carries; 0 = wheel + mount weight -->
  <arg name="gravity" default="earth"/>        <!-- earth | moon | mars: the bed's and Bullet's -->
  <arg name="bed" default="$(find regolith)/config/beds/default.yaml"/>  <!-- bed description -->
  <arg name="bed_file" default=""/>            <!-- a saved bed (~save_bed): loaded instead of preparing -->
  <arg name="rviz" default="false"/>
  <arg name="in_process" default="false"/>     <!-- true: both nodes in one process -->
  <arg name="radius" default="0.05"/>          <!-- m -->
  <arg name="width" default="0.04"/>           <!-- m -->
  <arg name="grousers" default="0"/>
  <arg name="grouser_height" default="0.0"/>   <!-- m -->
  <arg name="grouser_thickness" default="0.0"/> <!-- m -->
  <arg name="omega" default="1.0"/>            <!-- rad/s -->
  <arg name="drive_time" default="1.0"/>       <!-- s -->
  <arg name="sink_time" default="0.1"/>        <!-- s -->
  <arg name="ramp_time" default="0.05"/>       <!-- s -->
  <arg name="publish_clock" default="true"/>   <!-- the wheel node publishes /clock -->
  <arg name="terrain_config" default="$(find regolith)/config/ros/terrain.yaml"/>
  <arg name="wheel_config" default="$(find regolith)/config/ros/wheel.yaml"/>
  <arg name="node_output" default="screen"/>

  <param name="use_sim_time" value="true"/>

  <group>
    <!-- the terrain node's parameters: under /terrain_node in both ways of running -->
    <rosparam command="load" ns="terrain_node" file="$(arg terrain_config)"/>
    <param name="terrain_node/bed/description" type="str" value="$(arg bed)"/>
    <param name="terrain_node/bed/file" type="str" value="$(arg bed_file)"/>
    <param name="terrain_node/startup" type="str" value="$(eval 'load' if arg('bed_file') != '' else 'create')"/>
    <param name="terrain_node/bed/gravity" type="str" value="$(arg gravity)"/>
    <param name="terrain_node/publish_clock" type="bool" value="false"/>
    <rosparam command="load" ns="wheel_contact_node" file="$(arg wheel_config)"/>
    <param name="wheel_contact_node/mode" type="str" value="rig"/>
    <param name="wheel_contact_node/gravity" type="str" value="$(arg gravity)"/>
    <param name="wheel_contact_node/publish_clock" type="bool" value="$(arg publish_clock)"/>
    <param name="wheel_contact_node/rig/slip" type="double" value="$(arg slip)"/>
    <param name="wheel_contact_node/rig/normal_load" type="double" value="$(arg load)"/>
    <param name="wheel_contact_node/rig/wheel_radius" type="double" value="$(arg radius)"/>
    <param name="wheel_contact_node/rig/wheel_width" type="double" value="$(arg width)"/>
    <param name="wheel_contact_node/rig/grousers" type="int" value="$(arg grousers)"/>
    <param name="wheel_contact_node/rig/grouser_height" type="double" value="$(arg grouser_height)"/>
    <param name="wheel_contact_node/rig/grouser_thickness" type="double" value="$(arg grouser_thickness)"/>
    <param name="wheel_contact_node/rig/angular_velocity" type="double" value="$(arg omega)"/>
    <param name="wheel_contact_node/rig/drive_time" type="double" value="$(arg drive_time)"/>
    <param name="wheel_contact_node/rig/sink_time" type="double" value="$(arg sink_time)"/>
    <param name="wheel_contact_node/rig/ramp_time" type="double" value="$(arg ramp_time)"/>

    <node unless="$(arg in_process)" pkg="regolith" type="terrain_node" name="terrain_node"
          output="$(arg node_output)" required="true"/>
    <node unless="$(arg in_process)" pkg="regolith" type="wheel_contact_node" name="wheel_contact_node"
          output="$(arg node_output)" required="true"/>
    <node if="$(arg in_process)" pkg="regolith" type="wheel_terrain_in_process_node" name="wheel_contact_node"
          output="$(arg node_output)" required="true"/>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find regolith)/rviz/wheel.rviz"/>
</launch>
