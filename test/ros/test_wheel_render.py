#!/usr/bin/python3
"""rostest of scripts/render_rviz.sh on rviz/wheel.rviz.

The scene is published here, in the topics and frames the wheel view shows (a wheel marker, a
contact-force arrow and sinkage text on /wheel_contact_node/markers, grains on
/terrain_node/grains, the rut on /terrain_node/rut, map -> bed on /tf_static), so that the test does
not wait for a simulation. Asserts:
  01 a picture of the empty view (grid only) and one of the scene are written at the configured size
  02 the scene's picture is not blank: its pixels vary (standard deviation) and more than 1 % of
     them differ from the empty view's (ImageMagick's compare), i.e. rviz drew the topics
"""
import math
import os
import struct
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Point, TransformStamped
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import ColorRGBA
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPT = os.path.join(ROOT, "scripts", "render_rviz.sh")
CONFIG = os.path.join(ROOT, "rviz", "wheel.rviz")
W, H = 1280, 800  # the rviz configs' window


def magick(*args):
    r = subprocess.run(list(args), capture_output=True, text=True)
    return (r.stdout + r.stderr).strip()


def render(out):
    env = dict(os.environ, SIZE="%dx%d" % (W, H))
    r = subprocess.run(["bash", SCRIPT, out, CONFIG, "90"], capture_output=True, text=True, env=env, timeout=200)
    return r.returncode, r.stdout + r.stderr


class TestWheelRender(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_wheel_render", anonymous=True)
        cls.tmp = tempfile.mkdtemp(prefix="regolith_render_")

    def publish_scene(self):
        tf = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "map", "bed"
        t.transform.rotation.w = 1
        tf.publish(TFMessage(transforms=[t]))
        grains = rospy.Publisher("/terrain_node/grains", PointCloud2, queue_size=1, latch=True)
        pts = []
        for i in range(40):
            for j in range(20):
                x, y = 0.005 * i, -0.05 + 0.005 * j
                z = 0.02 - 0.004 * math.exp(-((y / 0.02) ** 2)) * (1 if x < 0.1 else 0)
                pts.append((x, y, z, 0.0015, 0.02 - z, 0.0))
        m = PointCloud2()
        m.header.frame_id = "bed"
        m.fields = [PointField(name=n, offset=4 * k, datatype=PointField.FLOAT32, count=1)
                    for k, n in enumerate(("x", "y", "z", "radius", "depth", "speed"))]
        m.point_step, m.height, m.width = 24, 1, len(pts)
        m.row_step, m.is_dense = 24 * len(pts), True
        m.data = b"".join(struct.pack("<6f", *p) for p in pts)
        grains.publish(m)
        markers = rospy.Publisher("/wheel_contact_node/markers", MarkerArray, queue_size=1, latch=True)
        wheel = Marker(ns="wheel", id=0, type=Marker.CYLINDER, action=Marker.ADD)
        wheel.header.frame_id = "bed"
        wheel.pose.position = Point(0.1, 0, 0.065)
        wheel.pose.orientation.x, wheel.pose.orientation.w = math.sin(math.pi / 4), math.cos(math.pi / 4)
        wheel.scale.x = wheel.scale.y = 0.1
        wheel.scale.z = 0.04
        wheel.color = ColorRGBA(0.75, 0.75, 0.8, 1.0)
        arrow = Marker(ns="contact_force", id=0, type=Marker.ARROW, action=Marker.ADD)
        arrow.header.frame_id = "bed"
        arrow.pose.orientation.w = 1
        arrow.points = [Point(0.1, 0, 0.065), Point(0.1, 0, 0.13)]
        arrow.scale.x, arrow.scale.y = 0.005, 0.01
        arrow.color = ColorRGBA(1.0, 0.3, 0.1, 1.0)
        markers.publish(MarkerArray(markers=[wheel, arrow]))
        self.keep = (tf, grains, markers)
        time.sleep(1.0)

    def test_01_02_picture_not_blank(self):
        empty, scene = os.path.join(self.tmp, "empty.png"), os.path.join(self.tmp, "scene.png")
        rc, log = render(empty)
        self.assertEqual(rc, 0, log)
        self.publish_scene()
        rc, log = render(scene)
        self.assertEqual(rc, 0, log)
        for p in (empty, scene):
            self.assertTrue(os.path.isfile(p), p)
            self.assertEqual(magick("identify", "-format", "%wx%h", p), "%dx%d" % (W, H))
        sd = float(magick("convert", scene, "-colorspace", "Gray", "-format", "%[fx:standard_deviation]", "info:"))
        self.assertGreater(sd, 0.01, "the scene's picture is uniform (std %.4f)" % sd)
        out = magick("compare", "-metric", "AE", "-fuzz", "5%", empty, scene, "null:")
        differing = float(out.split()[0])
        self.assertGreater(differing, 0.01 * W * H,
                           "only %d pixels differ from the empty view: rviz drew nothing" % differing)
        print("render: std %.3f, %d of %d pixels differ from the empty view" % (sd, differing, W * H))


if __name__ == "__main__":
    rostest.rosrun("regolith", "test_wheel_render", TestWheelRender, sys.argv)
