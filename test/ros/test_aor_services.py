#!/usr/bin/python3
"""rostest of launch/aor.launch (calibration_node) with tiny runs.

Asserts, in this order (unittest runs the tests by name):
  01 bad requests to /calibrate and /run_aor are answered at once (while the start-up test may still
     be running) with success: false and a message naming the field
  02 the start-up test of aor.launch publishes a finite angle on /aor/result (latched)
  03 a valid /run_aor succeeds, publishes its result and progress, particles (PointCloud2) and the
     apparatus markers
  04 a /calibrate against a recording set (1.62 m/s^2, written here) runs the factorial design, fits,
     confirms, returns an answer inside the box, publishes /calibration/result and writes a material
     YAML that loads, with its calibration block
  05 the node still answers after all that
"""
import math
import os
import sys
import tempfile
import time
import unittest

import rospy
import rostest
import yaml
from regolith.msg import AngleOfReposeResult, CalibrationResult, Progress
from regolith.srv import Calibrate, CalibrateRequest, RunAor, RunAorRequest
from sensor_msgs.msg import PointCloud2
from visualization_msgs.msg import MarkerArray
from topic_collector import Collector

PKG = "regolith"


class TestAorServices(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_aor_services", anonymous=True)
        cls.c = Collector("aor", "progress", "calibration", "clouds", "markers")
        rospy.Subscriber("/aor/result", AngleOfReposeResult, cls.c.add("aor"))
        rospy.Subscriber("/calibration/progress", Progress, cls.c.add("progress"))
        rospy.Subscriber("/calibration/result", CalibrationResult, cls.c.add("calibration"))
        rospy.Subscriber("/aor/particles", PointCloud2, cls.c.add("clouds"))
        rospy.Subscriber("/aor/apparatus", MarkerArray, cls.c.add("markers"))
        rospy.wait_for_service("/run_aor", timeout=60)
        rospy.wait_for_service("/calibrate", timeout=60)
        cls.run_aor = rospy.ServiceProxy("/run_aor", RunAor)
        cls.calibrate = rospy.ServiceProxy("/calibrate", Calibrate)
        cls.tmp = tempfile.mkdtemp(prefix="regolith_rostest_")

    def call_fast(self, proxy, req, needle, limit=10.0):
        t0 = time.time()
        res = proxy(req)
        dt = time.time() - t0
        self.assertFalse(res.success, "accepted a bad request: %s" % res.message)
        self.assertIn(needle, res.message)
        self.assertLess(dt, limit, "a bad request took %.1f s to answer" % dt)
        return res

    def test_01_bad_requests_named_at_once(self):
        def cal(**kw):
            r = CalibrateRequest()
            r.parameter_names = ["friction", "rolling_friction"]
            r.lower = [0.2, 0.01]
            r.upper = [0.5, 0.15]
            r.target_angle_deg = 40.9
            r.target_std_deg = 1.17
            for k, v in kw.items():
                setattr(r, k, v)
            return r

        res = self.call_fast(self.calibrate, cal(parameter_names=["frction", "rolling_friction"]), "parameter_names[0]")
        self.assertIn("frction", res.message)
        self.call_fast(self.calibrate, cal(lower=[0.5, 0.01], upper=[0.2, 0.15]), "lower[0] (friction)")
        self.call_fast(self.calibrate, cal(target_angle_deg=float("nan")), "target_angle_deg")
        self.call_fast(self.calibrate, cal(lower=[float("nan"), 0.01]), "lower[0]")
        self.call_fast(self.calibrate, cal(recording_set="/nonexistent/set"), "recording_set")
        self.call_fast(self.calibrate, cal(parameter_names=[], lower=[], upper=[]), "parameter_names: empty")
        self.call_fast(self.calibrate, cal(parameter_names=["", "friction"]), "parameter_names[0]: empty")
        self.call_fast(self.calibrate, cal(lower=[0.2]), "lower:")
        self.call_fast(self.calibrate, cal(design="sobol"), "design")
        self.call_fast(self.calibrate, cal(parameter_names=["friction", "surface_energy"], lower=[0.2, 0.0],
                                           upper=[0.5, 0.05]), "surface_energy")
        r = RunAorRequest(parameter_names=["bogus"], parameter_values=[1.0])
        self.call_fast(self.run_aor, r, "parameter_names[0]")
        r = RunAorRequest(parameter_names=["friction"], parameter_values=[float("nan")])
        self.call_fast(self.run_aor, r, "parameter_values[0] (friction)")
        r = RunAorRequest(parameter_names=["friction"], parameter_values=[])
        self.call_fast(self.run_aor, r, "parameter_values")
        r = RunAorRequest(method="sieve")
        self.call_fast(self.run_aor, r, "method")
        r = RunAorRequest(config_yaml="/nonexistent/aor.yaml")
        self.call_fast(self.run_aor, r, "config_yaml")

    def test_02_startup_result(self):
        m = self.c.wait("aor", lambda m: m.run_id.startswith("aor_"), 150)
        self.assertIsNotNone(m, "no start-up result on /aor/result")
        self.assertTrue(math.isfinite(m.angle_of_repose_deg), "start-up angle not finite")
        self.assertGreater(m.angle_of_repose_deg, 5.0)
        self.assertLess(m.angle_of_repose_deg, 85.0)
        self.assertGreater(m.particles, 0)

    def test_03_run_aor(self):
        req = RunAorRequest(parameter_names=["friction", "rolling_friction"], parameter_values=[0.3, 0.1])
        res = self.run_aor(req)
        self.assertTrue(res.success, res.message)
        self.assertIn("angle of repose", res.message)
        r = res.result
        self.assertTrue(math.isfinite(r.angle_of_repose_deg))
        self.assertEqual(list(r.parameter_names), ["friction", "rolling_friction"])
        self.assertGreater(len(r.profile_radius_m), 2)
        self.assertTrue(os.path.isdir(r.output_dir), r.output_dir)
        self.assertIsNotNone(self.c.wait("aor", lambda m: m.run_id == r.run_id, 5), "result not published")
        self.assertIsNotNone(self.c.wait("progress", lambda m: m.task == "run_aor" and m.run_id == r.run_id, 5),
                             "no progress for run_aor")
        cloud = self.c.wait("clouds", lambda m: m.width > 0, 5)
        self.assertIsNotNone(cloud, "no particle cloud")
        self.assertEqual([f.name for f in cloud.fields], ["x", "y", "z", "radius"])
        self.assertEqual(cloud.header.frame_id, "world")
        mk = self.c.wait("markers", lambda m: any(x.points for x in m.markers), 5)
        self.assertIsNotNone(mk, "no apparatus markers")

    def test_04_calibrate_against_recording_set(self):
        folder = os.path.join(self.tmp, "moon-aor")
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "manifest.yaml"), "w") as f:
            f.write("material: rostest simulant\nsource: generated by test_aor_services.py\nrecordings:\n"
                    "  - id: aor-moon\n    test: angle_of_repose\n"
                    "    conditions: {gravity_m_s2: 1.62, method: cylinder_lift}\n"
                    "    measured: {angle_of_repose_deg: 20.0, angle_of_repose_deg_std: 8.0}\n")
        material = os.path.join(self.tmp, "materials", "moon.yaml")
        req = CalibrateRequest(design="factorial", parameter_names=["friction"], lower=[0.3], upper=[0.8],
                               levels=4, recording_set=folder, output_material=material)
        res = self.calibrate(req)
        self.assertTrue(res.success, res.message)
        r = res.result
        self.assertEqual(r.design, "factorial")
        # 4 levels: the linear fit (2 coefficients) survives one failed tiny run.
        self.assertEqual(r.runs, 4)
        self.assertEqual(len(r.run_angles_deg), 4)
        self.assertEqual(len(r.design_points), 4)
        self.assertLessEqual(r.failed_runs, 1)
        self.assertAlmostEqual(r.gravity_m_s2, 1.62)
        self.assertIn("#aor-moon", r.target_source)
        self.assertAlmostEqual(r.target_angle_deg, 20.0)
        self.assertTrue(math.isfinite(r.r_squared))
        self.assertEqual(list(r.parameter_names), ["friction"])
        self.assertGreaterEqual(r.parameter_values[0], 0.3 - 1e-9)
        self.assertLessEqual(r.parameter_values[0], 0.8 + 1e-9)
        self.assertLessEqual(r.parameter_lower[0], r.parameter_values[0] + 1e-12)
        self.assertGreaterEqual(r.parameter_upper[0], r.parameter_values[0] - 1e-12)
        self.assertTrue(math.isfinite(r.confirmed_angle_deg), "no confirmation")
        self.assertEqual(r.material_yaml, material)
        with open(material) as f:
            doc = yaml.safe_load(f)
        self.assertAlmostEqual(doc["particle_particle"]["friction"], r.parameter_values[0], places=9)
        self.assertIn("calibration", doc)
        self.assertAlmostEqual(doc["calibration"]["gravity_m_s2"], 1.62)
        self.assertIsNotNone(self.c.wait("calibration", lambda m: m.material_yaml == material, 5),
                             "result not on /calibration/result")
        # the last progress message may arrive after the service returned (another topic)
        self.assertIsNotNone(self.c.wait("progress", lambda m: m.task == "calibrate" and m.phase.startswith("done"), 5),
                             "no 'done' progress message for the calibration")
        phases = set()
        with self.c.lock:
            for p in self.c.progress:
                if p.task == "calibrate":
                    phases.add(p.phase.split(":")[0])
        for ph in ("design", "run", "fit", "inverse", "confirm", "done"):
            self.assertIn(ph, phases)
        runs = [m for m in self.c.aor if "/run_" in m.run_id]
        self.assertGreaterEqual(len(runs), 4, "design runs not published on /aor/result")

    def test_05_still_serving(self):
        self.call_fast(self.calibrate, CalibrateRequest(parameter_names=["x"], lower=[0], upper=[1]),
                       "parameter_names[0]")


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_aor_services", TestAorServices, sys.argv)
