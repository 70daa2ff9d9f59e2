<!-- Angle-of-repose test and calibration as ROS services (calibration_node).
     roslaunch regolith aor.launch               pours the calibrated FJS-1 heap at start
                                                 (config/protocols/aor_fjs1.yaml: 3000 spheres of
                                                 1.5 mm through seed 000's lifted funnel, a couple
                                                 of minutes on 2 cores), prints its angle and
                                                 publishes it on /aor/result, then serves /run_aor,
                                                 /run_triaxial and /calibrate with that base
     roslaunch regolith aor.launch quick:=true   the same with the quick 1000-sphere test of
                                                 config/aor_quick.yaml (seconds; not a measurement)
     roslaunch regolith aor.launch rviz:=true    also opens rviz (rviz/aor.rviz): particles as
                                                 sensor_msgs/PointCloud2 on /aor/particles while a test
                                                 runs, funnel / cylinder and plate as mesh markers on
                                                 /aor/apparatus
     Arguments left empty keep the value of the config file; every parameter is documented there.
     The node refuses to start on a parameter it does not know (a misspelt key), and the launch
     then ends. -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="config" default="$(find regolith)/config/calibration.yaml"/>
  <arg name="quick" default="false"/>         <!-- true: config/aor_quick.yaml instead of aor_config -->
  <arg name="aor_config" default="$(find regolith)/config/protocols/aor_fjs1.yaml"/>  <!-- protocol YAML -->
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

  <node pkg="regolith" type="calibration_node" name="calibration_node" output="$(arg node_output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param unless="$(arg quick)" name="aor/config_yaml" type="str" value="$(arg aor_config)"/>
    <rosparam if="$(arg quick)" command="load" ns="aor" file="$(find regolith)/config/aor_quick.yaml"/>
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
