<!-- Triaxial compression tests as ROS services (calibration_node).
     roslaunch regolith triaxial.launch     runs the small default test of config/calibration.yaml
                                            (triaxial/: seed 002's three confining stresses, one
                                            process each, up to max_processes at once) at start,
                                            prints the peaks and the Mohr-Coulomb fit and publishes
                                            them on /triaxial/result, then serves /run_triaxial,
                                            /calibrate and /run_aor
     roslaunch regolith triaxial.launch run_at_start:=false   only serves
     /run_aor and the angle-of-repose half of /calibrate use the quick test of config/aor_quick.yaml.
     Arguments left empty keep the value of the config file; every parameter is documented there.
     The node refuses to start on a parameter it does not know (a misspelt key), and the launch
     then ends. -->
<launch>
  <arg name="config" default="$(find regolith)/config/calibration.yaml"/>
  <arg name="node_output" default="screen"/>
  <arg name="run_at_start" default="true"/>    <!-- true | false -->
  <arg name="startup_task" default="run_triaxial"/>  <!-- run_triaxial | run_aor | calibrate | none -->
  <arg name="triaxial_config_yaml" default=""/>  <!-- protocol YAML, e.g. $(find regolith)/config/protocols/triaxial.yaml -->
  <arg name="confining_stresses" default=""/>  <!-- Pa, a YAML list: "[6250, 12500, 25000]" -->
  <arg name="lateral" default=""/>             <!-- servo_cylinder | pressure_membrane -->
  <arg name="bond" default=""/>                <!-- none | parallel_bond -->
  <arg name="rolling" default=""/>             <!-- none | epsd2 | linear_spring_limit (reads rolling_friction) -->
  <arg name="particles" default=""/>           <!-- 0 = from porosity -->
  <arg name="max_axial_strain" default=""/>    <!-- -, where shearing stops -->
  <arg name="output_root" default=""/>         <!-- "" = $ROS_HOME/regolith -->
  <arg name="max_processes" default=""/>       <!-- tests at once (child processes) -->
  <arg name="in_process" default=""/>          <!-- true: simulate inside the node's process -->

  <node pkg="regolith" type="calibration_node" name="calibration_node" output="$(arg node_output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam command="load" ns="aor" file="$(find regolith)/config/aor_quick.yaml"/>
    <param name="run_at_start" type="bool" value="$(arg run_at_start)"/>
    <param name="startup_task" type="str" value="$(arg startup_task)"/>
    <param if="$(eval arg('triaxial_config_yaml') != '')" name="triaxial/config_yaml" type="str"
           value="$(arg triaxial_config_yaml)"/>
    <rosparam if="$(eval arg('confining_stresses') != '')" param="triaxial/confining_stresses"
              subst_value="true">$(arg confining_stresses)</rosparam>
    <param if="$(eval arg('lateral') != '')" name="triaxial/lateral" type="str" value="$(arg lateral)"/>
    <param if="$(eval arg('bond') != '')" name="triaxial/contact/bond" type="str" value="$(arg bond)"/>
    <param if="$(eval arg('rolling') != '')" name="triaxial/contact/rolling" type="str" value="$(arg rolling)"/>
    <param if="$(eval arg('particles') != '')" name="triaxial/particles" type="int" value="$(arg particles)"/>
    <param if="$(eval arg('max_axial_strain') != '')" name="triaxial/parameters/max_axial_strain" type="double"
           value="$(arg max_axial_strain)"/>
    <param if="$(eval arg('output_root') != '')" name="output_root" type="str" value="$(arg output_root)"/>
    <param if="$(eval arg('max_processes') != '')" name="max_processes" type="int" value="$(arg max_processes)"/>
    <param if="$(eval arg('in_process') != '')" name="in_process" type="bool" value="$(arg in_process)"/>
  </node>
</launch>
