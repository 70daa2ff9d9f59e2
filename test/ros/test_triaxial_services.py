#!/usr/bin/python3
"""rostest of launch/triaxial.launch (calibration_node's /run_triaxial) with tiny samples.

Asserts, in this order (unittest runs the tests by name):
  01 bad requests to /run_triaxial (unknown parameter, NaN, zero / negative / NaN confining stress,
     bad lateral mode, bad bond, mismatched lists, confining_stress as a parameter, a value the
     protocol rejects, a missing config file) and to /calibrate with a triaxial recording set are
     answered at once, while the start-up test may still be running, with success: false and a
     message naming the field
  02 the start-up test of triaxial.launch publishes a successful result on /triaxial/result
     (latched): one test per configured stress, finite peaks, curves, a Mohr-Coulomb fit
  03 a valid tiny /run_triaxial with two stresses succeeds: per-stress results with curves of equal
     length, peak = the curve's maximum, the peak at the higher stress above the one at the lower,
     the servo error and porosity reported, files written, the result and progress published
  04 the same with parallel bonds and the pressure membrane: bonds are created and reported
  05 /calibrate against a triaxial-only recording set (two stresses, written here) runs
     calibrate_triaxial: answer inside the box, measured peaks from the set, simulated peaks within
     15 % of them, both Mohr-Coulomb fits, the material file written, /calibration/result and
     triaxial progress published
  06 /calibrate against a set with an angle-of-repose and a triaxial recording runs and reports both
  07 the node still answers (a bad request at once, then a one-stress run) after all that
"""
import math
import os
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from regolith.msg import CalibrationResult, Progress, TriaxialCompressionResult
from regolith.srv import Calibrate, CalibrateRequest, RunTriaxial, RunTriaxialRequest
from topic_collector import Collector

PKG = "regolith"
# The tiny sample of tests 03-05: about 120 spheres in the node's 35 x 70 mm cell, sheared to 2 %.
TINY = dict(parameter_names=["max_axial_strain"], parameter_values=[0.02], particles=120)


def tiny(**kw):
    r = RunTriaxialRequest(**TINY)
    for k, v in kw.items():
        setattr(r, k, v)
    return r


class TestTriaxialServices(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_triaxial_services", anonymous=True)
        cls.c = Collector("results", "progress", "calibration", "calibration_progress")
        rospy.Subscriber("/triaxial/result", TriaxialCompressionResult, cls.c.add("results"))
        rospy.Subscriber("/triaxial/progress", Progress, cls.c.add("progress"))
        rospy.Subscriber("/calibration/result", CalibrationResult, cls.c.add("calibration"))
        rospy.Subscriber("/calibration/progress", Progress, cls.c.add("calibration_progress"))
        rospy.wait_for_service("/run_triaxial", timeout=60)
        rospy.wait_for_service("/calibrate", timeout=60)
        cls.run_triaxial = rospy.ServiceProxy("/run_triaxial", RunTriaxial)
        cls.calibrate = rospy.ServiceProxy("/calibrate", Calibrate)
        cls.tmp = tempfile.mkdtemp(prefix="regolith_rostest_triaxial_")
        cls.startup_stresses = rospy.get_param("/calibration_node/triaxial/confining_stresses")

    def call_fast(self, proxy, req, needle, limit=10.0):
        t0 = time.time()
        res = proxy(req)
        dt = time.time() - t0
        self.assertFalse(res.success, "accepted a bad request: %s" % res.message)
        self.assertIn(needle, res.message)
        self.assertLess(dt, limit, "a bad request took %.1f s to answer" % dt)
        return res

    def check_result(self, r, stresses):
        """Per-stress consistency of a successful result."""
        self.assertTrue(r.success, r.message)
        self.assertEqual(len(r.tests), len(stresses))
        for t, s3 in zip(r.tests, stresses):
            self.assertTrue(t.ok, t.error)
            self.assertAlmostEqual(t.confining_stress_pa, s3)
            n = len(t.axial_strain)
            self.assertGreater(n, 2, "no curve at %g Pa" % s3)
            for arr in (t.deviatoric_stress_pa, t.volumetric_strain, t.sigma_axial_pa, t.sigma_lateral_pa,
                        t.servo_error, t.bonds_intact):
                self.assertEqual(len(arr), n)
            self.assertTrue(all(math.isfinite(x) for x in t.deviatoric_stress_pa))
            self.assertTrue(math.isfinite(t.peak_deviatoric_stress_pa))
            self.assertGreater(t.peak_deviatoric_stress_pa, 0.0)
            # The reported peak is the curve's maximum, at its strain.
            k = max(range(n), key=lambda i: t.deviatoric_stress_pa[i])
            self.assertAlmostEqual(t.peak_deviatoric_stress_pa, t.deviatoric_stress_pa[k],
                                   delta=1e-6 * abs(t.deviatoric_stress_pa[k]) + 1e-9)
            self.assertAlmostEqual(t.axial_strain_at_peak, t.axial_strain[k], delta=1e-9)
            self.assertTrue(math.isfinite(t.residual_deviatoric_stress_pa))
            self.assertGreater(t.inertial_number, 0.0)
            self.assertTrue(math.isfinite(t.servo_error_max))
            self.assertGreaterEqual(t.servo_error_max, 0.0)
            self.assertGreater(t.porosity, 0.2)
            self.assertLess(t.porosity, 0.7)
            self.assertGreater(t.particles, 0)
            self.assertTrue(os.path.isfile(os.path.join(t.output_dir, "curve.csv")), t.output_dir)

    def test_01_bad_requests_named_at_once(self):
        nan = float("nan")
        res = self.call_fast(self.run_triaxial, RunTriaxialRequest(parameter_names=["frction"], parameter_values=[0.3]),
                             "parameter_names[0]")
        self.assertIn("frction", res.message)
        self.call_fast(self.run_triaxial, RunTriaxialRequest(parameter_names=["friction"], parameter_values=[nan]),
                       "parameter_values[0] (friction)")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(parameter_names=["friction"], parameter_values=[]),
                       "parameter_values")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(parameter_names=["porosity"], parameter_values=[0.9]),
                       "parameter_values[0] (porosity)")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(parameter_names=["confining_stress"], parameter_values=[1e4]),
                       "parameter_names[0]")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(confining_stresses_pa=[-6250.0]), "confining_stresses_pa[0]")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(confining_stresses_pa=[6250.0, 0.0]), "confining_stresses_pa[1]")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(confining_stresses_pa=[nan]), "confining_stresses_pa[0]")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(lateral="rubber_band"), "lateral")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(bond="glue"), "bond")
        self.call_fast(self.run_triaxial, RunTriaxialRequest(config_yaml="/nonexistent/triaxial.yaml"), "config_yaml")
        # /calibrate with triaxial targets: the request is checked before anything runs.
        folder = self.write_set()
        res = self.call_fast(self.calibrate, CalibrateRequest(parameter_names=["frction"], lower=[0.2], upper=[0.5],
                                                              recording_set=folder), "parameter_names[0]")
        self.assertIn("frction", res.message)
        self.call_fast(self.calibrate, CalibrateRequest(parameter_names=["friction"], lower=[0.5], upper=[0.2],
                                                        recording_set=folder), "lower[0] (friction)")
        self.call_fast(self.calibrate, CalibrateRequest(parameter_names=["friction"], lower=[nan], upper=[0.5],
                                                        recording_set=folder), "lower[0] (friction)")
        self.call_fast(self.calibrate, CalibrateRequest(parameter_names=["friction"], lower=[0.2], upper=[0.5],
                                                        design="morris", recording_set=folder), "design")
        # A set with both test types calibrates the same parameters against each: a triaxial-only
        # parameter is refused, naming it.
        mixed = self.write_set("mixed-bad", self.PEAKS[:1], aor=True)
        self.call_fast(self.calibrate, CalibrateRequest(parameter_names=["porosity"], lower=[0.35], upper=[0.45],
                                                        recording_set=mixed), "parameter_names[0]")

    # Peaks the tiny sample gives at friction 0.5 (about 17 and 34 kPa at 12.5 and 25 kPa), so that
    # a calibration over friction 0.2-0.9 can reach them.
    PEAKS = (("t-12k", 12500, 17000), ("t-25k", 25000, 34400))

    def write_set(self, name="tiny-triaxial", peaks=PEAKS, aor=False):
        folder = os.path.join(self.tmp, name)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "manifest.yaml"), "w") as f:
            f.write("material: rostest simulant\nsource: generated by test_triaxial_services.py\nrecordings:\n")
            if aor:
                f.write("  - id: aor-earth\n    test: angle_of_repose\n"
                        "    conditions: {gravity_m_s2: 9.81, method: cylinder_lift}\n"
                        "    measured: {angle_of_repose_deg: 20.0, angle_of_repose_deg_std: 8.0}\n")
            for rid, s3, q in peaks:
                f.write("  - id: %s\n    test: triaxial\n    conditions: {confining_stress_pa: %d, gravity_m_s2: 0}\n"
                        "    measured: {peak_deviatoric_stress_pa: %d}\n" % (rid, s3, q))
        return folder

    def check_triaxial_calibration(self, r, peaks, material):
        self.assertIn("triaxial", list(r.calibrated_tests))
        self.assertTrue(r.triaxial_ok, r.triaxial_message)
        self.assertEqual(list(r.triaxial_parameter_names), ["friction"])
        self.assertGreaterEqual(r.triaxial_parameter_values[0], 0.2 - 1e-9)
        self.assertLessEqual(r.triaxial_parameter_values[0], 0.9 + 1e-9)
        self.assertEqual(list(r.triaxial_confining_stresses_pa), [float(p[1]) for p in peaks])
        self.assertEqual(list(r.triaxial_measured_peaks_pa), [float(p[2]) for p in peaks])
        self.assertEqual(len(r.triaxial_simulated_peaks_pa), len(peaks))
        for sim, (_, _, q) in zip(r.triaxial_simulated_peaks_pa, peaks):
            self.assertLess(abs(sim / q - 1), 0.15, "simulated %g vs measured %g" % (sim, q))
        self.assertLess(r.triaxial_max_peak_error, 0.15)
        self.assertEqual(r.triaxial_material_yaml, material)
        self.assertTrue(os.path.isfile(material), material)

    def test_02_startup_result(self):
        m = self.c.wait("results", lambda m: m.run_id.startswith("triaxial_"), 100)
        self.assertIsNotNone(m, "no start-up result on /triaxial/result")
        self.check_result(m, self.startup_stresses)
        self.assertEqual(list(m.parameter_names), [])
        if len(set(self.startup_stresses)) >= 2:
            self.assertTrue(m.mohr_coulomb_valid, m.warnings)
            self.assertTrue(math.isfinite(m.friction_angle_deg))
            self.assertGreater(m.friction_angle_deg, 5.0)
            self.assertLess(m.friction_angle_deg, 80.0)

    def test_03_run_triaxial_tiny(self):
        stresses = [12500.0, 50000.0]
        res = self.run_triaxial(tiny(confining_stresses_pa=stresses, seed=3))
        self.check_result(res.result, stresses)
        self.assertTrue(res.success, res.message)
        self.assertIn("peak q", res.message)
        r = res.result
        self.assertEqual(list(r.parameter_names), TINY["parameter_names"])
        self.assertEqual(r.lateral, "servo_cylinder")
        self.assertEqual(r.bond, "none")
        self.assertEqual(r.seed, 3)
        # Seed 002 Table 3: the peak grows with the confining stress (4x here).
        self.assertGreater(r.tests[1].peak_deviatoric_stress_pa, r.tests[0].peak_deviatoric_stress_pa)
        for t in r.tests:
            self.assertLessEqual(max(t.axial_strain), 0.02 + 0.001)  # the last point may pass the end by a step
            self.assertEqual(t.bonds_created, 0)
        self.assertTrue(r.mohr_coulomb_valid, r.warnings)
        self.assertTrue(math.isfinite(r.friction_angle_deg))
        self.assertIsNotNone(self.c.wait("results", lambda m: m.run_id == r.run_id, 5), "result not published")
        p = self.c.wait("progress", lambda m: m.task == "run_triaxial" and m.run_id.startswith(r.run_id + "/test_")
                        and m.phase == "shear", 5)
        self.assertIsNotNone(p, "no shear progress on /triaxial/progress")
        self.assertIsNotNone(self.c.wait("progress", lambda m: m.run_id == r.run_id and m.phase == "done", 5),
                             "no final progress")

    def test_04_run_triaxial_bonded(self):
        res = self.run_triaxial(tiny(confining_stresses_pa=[12500.0], bond="parallel_bond", lateral="pressure_membrane"))
        self.check_result(res.result, [12500.0])
        self.assertEqual(res.result.bond, "parallel_bond")
        self.assertEqual(res.result.lateral, "pressure_membrane")
        t = res.result.tests[0]
        self.assertGreater(t.bonds_created, 0)
        self.assertLessEqual(t.bonds_broken, t.bonds_created)
        self.assertFalse(res.result.mohr_coulomb_valid)  # one stress: no fit, and no error either

    def test_05_calibrate_triaxial_targets(self):
        folder = self.write_set()
        material = os.path.join(self.tmp, "materials", "tiny.yaml")
        req = CalibrateRequest(parameter_names=["friction"], lower=[0.2], upper=[0.9], levels=3, recording_set=folder,
                               output_material=material)
        res = self.calibrate(req)
        self.assertTrue(res.success, res.message)
        r = res.result
        self.assertEqual(list(r.calibrated_tests), ["triaxial"])
        self.check_triaxial_calibration(r, self.PEAKS, material)
        # Two distinct stresses: both envelopes fitted.
        self.assertTrue(math.isfinite(r.triaxial_measured_friction_angle_deg))
        self.assertTrue(math.isfinite(r.triaxial_simulated_friction_angle_deg))
        self.assertIsNotNone(self.c.wait("calibration", lambda m: m.triaxial_material_yaml == material, 5),
                             "result not on /calibration/result")
        self.assertIsNotNone(self.c.wait("calibration_progress", lambda m: m.phase.startswith("triaxial:"), 5),
                             "no triaxial progress on /calibration/progress")

    def test_06_calibrate_aor_and_triaxial_targets(self):
        peaks = self.PEAKS[:1]
        folder = self.write_set("mixed", peaks, aor=True)
        material = os.path.join(self.tmp, "materials", "mixed.yaml")
        req = CalibrateRequest(parameter_names=["friction"], lower=[0.2], upper=[0.9], levels=3, recording_set=folder,
                               output_material=material)
        res = self.calibrate(req)
        self.assertTrue(res.success, res.message)
        self.assertIn("angle of repose:", res.message)
        self.assertIn("triaxial:", res.message)
        r = res.result
        self.assertEqual(list(r.calibrated_tests), ["angle_of_repose", "triaxial"])
        # The AoR part as /calibrate alone gives it ...
        self.assertEqual(r.runs, 3)
        self.assertIn("#aor-earth", r.target_source)
        self.assertEqual(r.material_yaml, material)
        self.assertTrue(os.path.isfile(material))
        # ... and the triaxial part beside it; one stress: no envelope.
        self.check_triaxial_calibration(r, peaks, os.path.join(self.tmp, "materials", "mixed_triaxial.yaml"))
        self.assertTrue(math.isnan(r.triaxial_measured_friction_angle_deg))

    def test_07_still_serving(self):
        self.call_fast(self.run_triaxial, RunTriaxialRequest(confining_stresses_pa=[0.0]), "confining_stresses_pa[0]")
        res = self.run_triaxial(tiny(confining_stresses_pa=[25000.0]))
        self.assertTrue(res.success, res.message)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_triaxial_services", TestTriaxialServices, sys.argv)
