#!/bin/bash
# Installs what regolith needs from Debian 12's own archive (ROS 1 is packaged by Debian).
# Idempotent: skips apt when every package is already installed.
set -eo pipefail
PKGS="catkin libroscpp-dev ros-message-generation ros-message-runtime libstd-msgs-dev libgeometry-msgs-dev
 libsensor-msgs-dev libvisualization-msgs-dev libnav-msgs-dev ros-std-msgs ros-geometry-msgs ros-sensor-msgs
 ros-visualization-msgs ros-nav-msgs ros-actionlib-msgs ros-tf2-msgs ros-rosgraph-msgs ros-std-srvs
 python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-visualization-msgs python3-nav-msgs
 python3-tf2-msgs libtf2-ros-dev liburdf-dev liburdfdom-dev libbullet-dev libeigen3-dev libgtest-dev
 librostest-dev python3-rostest python3-roslaunch python3-rosmaster python3-rosservice python3-rostopic
 python3-rosnode python3-rosparam librosbag-dev python3-rosbag rosout rosbash rospack-tools cmake g++
 libyaml-cpp-dev python3-matplotlib python3-numpy python3-yaml python3-scipy
 libnodeletlib-dev libnodelet-dev libnodeletlib-tools ros-robot-state-publisher rviz xvfb xauth imagemagick
 slurm-wlm munge"
missing=""
for p in $PKGS; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"; done
if [ -n "$missing" ]; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 install -y --no-install-recommends $missing
fi
