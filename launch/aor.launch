<!-- Angle-of-repose test and calibration as ROS services (calibration_node).
     roslaunch regolith aor.launch               runs the small default test of config/calibration.yaml
                                                 at start, prints its angle and publishes it on
                                                 /aor/result, then serves /run_aor and /calibrate
     roslaunch regolith aor.launch rviz:=true    also opens rviz (rviz/aor.rviz): particles as
                                                 sensor_msgs/PointCloud2 on /aor/particles while a test
                                                 runs, funnel / cylinder and plate as mesh markers on
                                                 /aor/apparatus
     Arguments left empty keep the value of the config file; every parameter is documented there. -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="config" default="$(find regolith)/config/calibration.yaml"/>
  <arg name="node_output" default="screen"/>
  <arg name="run_at_start" default=""/>       <!-- true | false -->
  <arg name="startup_task" default=""/>       <!-- run_aor | calibrate | none -->
  <arg name="method" default=""/>             <!-- funnel | funnel_lifted | cylinder_lift -->
  <arg name="particles" default=""/>
  <arg name="gravity" default=""/>            <!-- m/s^2 -->
  <arg name="max_time" default=""/>           <!-- s of simulated time per run -->
  <arg name="output_root" default=""/>        <!-- "" = $ROS_HOME/regolith -->
  <arg name="max_processes" default=""/>
  <arg name="in_process" default=""/>         <!-- true: simulate inside the node's process -->
  <arg name="publish_particles" default=""/>  <!-- true | false -->

  <node pkg="regolith" type="calibration_node" name="calibration_node" output="$(arg node_output)">
    <rosparam command="load" file="$(arg config)"/>
    <param if="$(eval arg('run_at_start') != '')" name="run_at_start" type="bool" value="$(arg run_at_start)"/>
    <param if="$(eval arg('startup_task') != '')" name="startup_task" type="str" value="$(arg startup_task)"/>
    <param if="$(eval arg('method') != '')" name="aor/method" type="str" value="$(arg method)"/>
    <param if="$(eval arg('particles') != '')" name="aor/particles" type="int" value="$(arg particles)"/>
    <param if="$(eval arg('gravity') != '')" name="aor/gravity" type="double" value="$(arg gravity)"/>
    <param if="$(eval arg('max_time') != '')" name="aor/max_time" type="double" value="$(arg max_time)"/>
    <param if="$(eval arg('output_root') != '')" name="output_root" type="str" value="$(arg output_root)"/>
    <param if="$(eval arg('max_processes') != '')" name="max_processes" type="int" value="$(arg max_processes)"/>
    <param if="$(eval arg('in_process') != '')" name="in_process" type="bool" value="$(arg in_process)"/>
    <param if="$(eval arg('publish_particles') != '')" name="publish_particles" type="bool"
           value="$(arg publish_particles)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find regolith)/rviz/aor.rviz"/>
</launch>
