<!-- The DEM soil bin (terrain_node).
     roslaunch regolith terrain.launch               prepares the default bed (config/beds/default.yaml,
                                                     the shipped calibrated FJS-1 material; under two
                                                     minutes on 2 cores), publishes it and serves
                                                     ~create_bed, ~load_bed, ~save_bed, ~reset_bed,
                                                     ~run_plate_sinkage, ~run_shear
     roslaunch regolith terrain.launch rviz:=true    also opens rviz (rviz/terrain.rviz)
     roslaunch regolith terrain.launch bed_file:=/path/bed.yaml    loads a saved bed instead
     Every parameter is documented in config/ros/terrain.yaml; doc/ros.md lists topics and services. -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="bed" default="$(find regolith)/config/beds/default.yaml"/>  <!-- bed description -->
  <arg name="bed_file" default=""/>          <!-- a saved bed: loaded instead of preparing -->
  <arg name="material" default=""/>          <!-- calibrated material; "" = the description's -->
  <arg name="config" default="$(find regolith)/config/ros/terrain.yaml"/>
  <arg name="node_output" default="screen"/>
  <arg name="publish_clock" default="true"/>  <!-- the terrain node owns simulated time here -->
  <arg name="output_root" default=""/>

  <node pkg="regolith" type="terrain_node" name="terrain_node" output="$(arg node_output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="startup" type="str" value="$(eval 'load' if arg('bed_file') != '' else 'create')"/>
    <param name="bed/description" type="str" value="$(arg bed)"/>
    <param name="bed/file" type="str" value="$(arg bed_file)"/>
    <param name="bed/material" type="str" value="$(arg material)"/>
    <param name="publish_clock" type="bool" value="$(arg publish_clock)"/>
    <param if="$(eval arg('output_root') != '')" name="output_root" type="str" value="$(arg output_root)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find regolith)/rviz/terrain.rviz"/>
</launch>
