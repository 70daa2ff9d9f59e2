#!/usr/bin/python3
"""rostest of launch/explain.launch (calibration_node's /explain_mismatch) on a tiny concealed set.

The set is made here with regolith_explain --generate (the engine with rolling resistance 0.25
switched on, friction 0.5, four confining stresses, 4 % noise, about 210 spheres of 3.2-4.8 mm in a
40 x 20 mm cell, sheared fast: inertial number 1e-2 to 4 % strain). The analysis screens two
candidates (rolling_resistance, stiffness) and fits one, with one noise seed: about 60 simulations
of half a second of CPU each, run once through the service and once through the command-line tool.

Asserts, in this order (unittest runs the tests by name):
  01 bad requests are answered at once with success: false and a message naming the field
     (recordings missing / empty / without manifest, baseline
     missing / empty / malformed, one angle_of_repose recording, a mixed set, a triaxial
     config_yaml for an AoR set, unknown candidate, negative seeds and counts, unknown protocol
     parameter, bad free range, bad scale, missing config_yaml)
  02 the real analysis through the service: success; a second request while it runs is answered
     "busy" (~queue_timeout 1 s); its answer is the one regolith_explain prints and writes for the
     same inputs (an independent front end over the same core, run from the same build folder as
     the node: verdict, winner, fitted strength, free values, chi-squares, held-out errors, ranked
     candidates, the sentence and the conclusion); the concealed mechanism is named (the label the
     test wrote, not a stored number) and the held-out error falls; the latched /mismatch/result
     carries the same result; progress on /calibration/progress ends with "done"; the report
     folder and the improved material file exist
  03 an angle-of-repose set (rolling resistance 0.4 concealed in 500-grain piles at three gravities
     and two grain sizes) through the same service: the AoR protocol runs, the mechanism is named
     and the held-out error falls
  04 the node still answers after that
"""
import math
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest
import yaml
from regolith.msg import MismatchResult, Progress
from regolith.srv import ExplainMismatch, ExplainMismatchRequest
from topic_collector import Collector

PKG = "regolith"
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PROTOCOL = os.path.join(ROOT, "config", "protocols", "triaxial.yaml")
BASELINE = os.path.join(ROOT, "test", "data", "mismatch", "tiny_friction_only.yaml")
# The hidden truth's cell (regolith_explain --set): recorded in the set as its conditions.
CELL = ["sample.height=0.04", "sample.diameter=0.02", "sample.d_min=0.0032", "sample.d_max=0.0048",
        "youngs_modulus=2e7", "inertial_number=1e-2", "max_axial_strain=0.04", "gravity=9.81", "porosity=0.42"]
TRUTH = ("rolling_resistance", 0.25)
# The analysis, in both front ends.
CANDIDATES = ["rolling_resistance", "stiffness"]
FREE = ("friction", 0.2, 1.0)
OVERRIDES = (("inertial_number", 1e-2),)
FITS, NOISE_SEEDS, SEED = 1, 1, 500
# The angle-of-repose case: a friction-only baseline (rough plate), a tiny pile.
AOR_BASELINE = os.path.join(ROOT, "test", "data", "mismatch", "aor_friction_only.yaml")
AOR_TRUTH = ("rolling_resistance", 0.4)
AOR_CANDIDATES = ["rolling_resistance", "damping"]
# The protocol file carries the baseline's physics too, so that the generated truth differs from
# the baseline only by the concealed mechanism (and its friction of 0.5).
AOR_PROTOCOL = """method: cylinder_lift
geometry: {plate_diameter: 0.08, cylinder_diameter: 0.024, cylinder_height: 0.04, lift_speed: 0.1}
particles: {count: 500, d50: 3.0e-3}
material: {name: tiny_aor, density: 2650, youngs_modulus: 2.0e6, poisson_ratio: 0.3}
contact: {normal: hertz, damping: restitution, tangential: linear_coulomb, rolling: linear_spring_limit, adhesion: none, bond: none}
particle_particle: {restitution: 0.5, friction: 0.3, rolling_friction: 0}
particle_wall: {restitution: 0.5, friction: 0.5, rolling_friction: 0.5}
run: {threads: 1, max_time: 6}
measure: {num_sections: 18, bin_width_d50: 0.5, min_fit_fraction: 0.6}
"""


def close(a, b, rel=1e-6):
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return abs(a - b) <= rel * max(abs(a), abs(b)) + 1e-12


class TestExplainServices(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_explain_services", anonymous=True)
        cls.c = Collector("results", "progress")
        rospy.Subscriber("/mismatch/result", MismatchResult, cls.c.add("results"))
        rospy.Subscriber("/calibration/progress", Progress, cls.c.add("progress"))
        rospy.wait_for_service("/explain_mismatch", timeout=60)
        cls.explain = rospy.ServiceProxy("/explain_mismatch", ExplainMismatch)
        cls.tmp = tempfile.mkdtemp(prefix="regolith_rostest_explain_")
        cls.tool = cls.tool_beside_node()
        print("regolith_explain: %s" % cls.tool, file=sys.stderr)
        cls.set = os.path.join(cls.tmp, "set")
        cmd = [cls.tool, "--generate", cls.set, "--key", os.path.join(cls.tmp, "key.yaml"), "--mechanism", TRUTH[0],
               "--strength", str(TRUTH[1]), "--noise", "0.04", "--config", PROTOCOL, "--set", "friction=0.5",
               "--set", "run.seed=13", "--processes", "1"]
        for kv in CELL:
            cmd += ["--set", kv]
        subprocess.run(cmd, check=True, env=cls.env())
        # An angle-of-repose set: rolling resistance 0.4 in piles of 500 soft 3 mm spheres lifted
        # out of a cylinder, three gravities x two grain sizes, 1 deg of noise.
        cls.aor_protocol = os.path.join(cls.tmp, "aor_tiny.yaml")
        with open(cls.aor_protocol, "w") as f:
            f.write(AOR_PROTOCOL)
        cls.aor_set = os.path.join(cls.tmp, "aor_set")
        subprocess.run([cls.tool, "--generate", cls.aor_set, "--test", "angle_of_repose", "--key",
                        os.path.join(cls.tmp, "aor_key.yaml"), "--mechanism", AOR_TRUTH[0], "--strength", str(AOR_TRUTH[1]),
                        "--config", cls.aor_protocol, "--set", "friction=0.5", "--angle-noise", "1.0",
                        "--noise-seed", "77", "--set", "run.seed=41", "--processes", "1"], check=True, env=cls.env())

    @staticmethod
    def env():
        e = dict(os.environ)
        e["OMP_NUM_THREADS"] = "1"
        return e

    @staticmethod
    def tool_beside_node():
        """regolith_explain of the build folder whose calibration_node runs (rosrun would search every one)."""
        uri = rosnode.get_api_uri(rosgraph.Master("/test_explain_services"), "/calibration_node")
        pid = xmlrpc.client.ServerProxy(uri).getPid("/test_explain_services")[2]
        exe = os.path.realpath("/proc/%d/exe" % pid)
        tool = os.path.join(os.path.dirname(exe), "regolith_explain")
        assert os.access(tool, os.X_OK), "no regolith_explain beside %s" % exe
        return tool

    def request(self, **kw):
        r = ExplainMismatchRequest(recordings=self.set, baseline=BASELINE, candidates=list(CANDIDATES),
                                   free_parameter_names=[FREE[0]], free_lower=[FREE[1]], free_upper=[FREE[2]],
                                   config_yaml=PROTOCOL, parameter_names=[n for n, _ in OVERRIDES],
                                   parameter_values=[v for _, v in OVERRIDES], fits=FITS, noise_seeds=NOISE_SEEDS,
                                   seed=SEED)
        for k, v in kw.items():
            setattr(r, k, v)
        return r

    def call_fast(self, req, needle, limit=10.0):
        t0 = time.time()
        res = self.explain(req)
        dt = time.time() - t0
        self.assertFalse(res.success, "accepted a bad request: %s" % res.message)
        self.assertTrue(res.message.startswith(needle), "'%s' does not start with '%s'" % (res.message, needle))
        self.assertLess(dt, limit, "a bad request took %.1f s to answer" % dt)
        return res

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_01_bad_requests_named_at_once(self):
        nan = float("nan")
        missing = os.path.join(self.tmp, "no-such-set")
        res = self.call_fast(self.request(recordings=missing), "recordings")
        self.assertIn(missing, res.message)
        self.call_fast(self.request(recordings=""), "recordings")
        os.makedirs(os.path.join(self.tmp, "empty-folder"), exist_ok=True)
        self.call_fast(self.request(recordings=os.path.join(self.tmp, "empty-folder")), "recordings")
        aor_only = self.write("aor-only/manifest.yaml",
                              "material: rostest simulant\nrecordings:\n  - id: aor-earth\n    test: angle_of_repose\n"
                              "    conditions: {gravity_m_s2: 9.81, method: cylinder_lift}\n"
                              "    measured: {angle_of_repose_deg: 20.0}\n")
        # one angle of repose: leave-one-condition-out needs two conditions
        res = self.call_fast(self.request(recordings=os.path.dirname(aor_only), config_yaml=self.aor_protocol,
                                          parameter_names=[], parameter_values=[]), "recordings")
        self.assertIn("at least 2", res.message)
        mixed = self.write("mixed/manifest.yaml",
                           "material: rostest simulant\nrecordings:\n  - id: aor-earth\n    test: angle_of_repose\n"
                           "    conditions: {gravity_m_s2: 9.81, method: cylinder_lift}\n"
                           "    measured: {angle_of_repose_deg: 20.0}\n"
                           "  - id: tx\n    test: triaxial\n    conditions: {confining_stress_pa: 1e4, gravity_m_s2: 9.81}\n"
                           "    measured: {peak_deviatoric_stress_pa: 3e4}\n")
        res = self.call_fast(self.request(recordings=os.path.dirname(mixed)), "recordings")
        self.assertIn("split the set", res.message)
        # an angle-of-repose set checked against the AoR protocol: a triaxial file is refused
        self.call_fast(self.request(recordings=self.aor_set, baseline=AOR_BASELINE, parameter_names=[],
                                    parameter_values=[]), "config_yaml")
        self.call_fast(self.request(baseline=""), "baseline")
        res = self.call_fast(self.request(baseline=os.path.join(self.tmp, "none.yaml")), "baseline")
        self.assertIn("none.yaml", res.message)
        self.call_fast(self.request(baseline=self.write("bad_material.yaml", "material: {density: -3}\n")), "baseline")
        res = self.call_fast(self.request(candidates=["rolling_resistence"]), "candidates[0]")
        self.assertIn("rolling_resistence", res.message)
        self.call_fast(self.request(candidates=["stiffness", "stiffness"]), "candidates[1]")
        self.call_fast(self.request(design_seeds=-1), "design_seeds")
        self.call_fast(self.request(noise_seeds=-2), "noise_seeds")
        self.call_fast(self.request(fits=-1), "fits")
        self.call_fast(self.request(seed=-5), "seed")
        res = self.call_fast(self.request(parameter_names=["frction"], parameter_values=[0.3]), "parameter_names[0]")
        self.assertIn("frction", res.message)
        self.call_fast(self.request(parameter_names=["confining_stress"], parameter_values=[1e4]), "parameter_names[0]")
        self.call_fast(self.request(parameter_names=["friction"], parameter_values=[nan]), "parameter_values[0]")
        self.call_fast(self.request(free_lower=[0.9], free_upper=[0.2]), "free_lower[0] (friction)")
        self.call_fast(self.request(free_parameter_names=["gravity"]), "free_parameter_names[0]")
        self.call_fast(self.request(sample_scale=nan), "sample_scale")
        self.call_fast(self.request(alpha=1.5), "alpha")
        self.call_fast(self.request(config_yaml=os.path.join(self.tmp, "none_triaxial.yaml")), "config_yaml")
        self.call_fast(self.request(out_dir=self.write("a_file", "x\n")), "out_dir")

    def run_cli(self, out):
        cmd = [self.tool, self.set, "--baseline", BASELINE, "--out", out, "--config", PROTOCOL,
               "--candidates", ",".join(CANDIDATES), "--free", "%s=%g:%g" % FREE, "--fits", str(FITS),
               "--noise-seeds", str(NOISE_SEEDS), "--seed", str(SEED), "--processes", "1", "--no-plot"]
        for n, v in OVERRIDES:
            cmd += ["--set", "%s=%r" % (n, v)]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, env=self.env())
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        with open(os.path.join(out, "result.yaml")) as f:
            return p.stdout, yaml.safe_load(f)

    def test_02_analysis_agrees_with_the_command_line(self):
        out = os.path.join(self.tmp, "service_report")
        answer = {}
        proxy = rospy.ServiceProxy("/explain_mismatch", ExplainMismatch)  # one per thread
        worker = threading.Thread(target=lambda: answer.setdefault("res", proxy(self.request(out_dir=out))))
        worker.start()
        # While it runs, a second valid request waits ~queue_timeout and is answered busy.
        started = self.c.wait("progress", lambda m: m.task == "explain_mismatch" and m.phase == "baseline design", 60)
        self.assertIsNotNone(started, "no explain_mismatch progress on /calibration/progress")
        t0 = time.time()
        busy = self.explain(self.request(out_dir=os.path.join(self.tmp, "second")))
        self.assertFalse(busy.success)
        self.assertTrue(busy.message.startswith("busy"), busy.message)
        self.assertIn("explain_mismatch", busy.message)
        self.assertLess(time.time() - t0, 15)
        worker.join(1000)
        self.assertFalse(worker.is_alive(), "the analysis did not answer within 1000 s")
        res = answer["res"]
        self.assertTrue(res.success, res.message)
        r = res.result
        self.assertTrue(r.ok, r.message)
        self.assertEqual(r.report_dir, out)
        self.assertEqual(res.message, r.conclusion)

        # The command-line tool over the same core, same inputs, same build.
        stdout, y = self.run_cli(os.path.join(self.tmp, "cli_report"))
        self.assertIn(r.sentence, stdout)
        self.assertIn(r.conclusion, stdout)
        self.assertEqual(r.verdict, y["verdict"])
        self.assertEqual(r.winner, y["winner"] or "")
        self.assertTrue(close(r.winner_value, float(y["strength"])), (r.winner_value, y["strength"]))
        base = y["baseline"]
        self.assertEqual(list(r.free_parameter_names), [FREE[0]])
        self.assertTrue(close(r.baseline_free_values[0], float(base[FREE[0]]["value"])))
        self.assertTrue(close(r.baseline_chi2, float(base["chi2"])))
        self.assertEqual(r.dof, int(base["dof"]))
        self.assertTrue(close(r.baseline_p_value, float(base["p_value"])))
        self.assertTrue(close(r.baseline_aic, float(base["aic"])))
        self.assertTrue(close(r.baseline_heldout_rms, float(base["heldout_rms_z"])))
        self.assertTrue(close(r.improved_chi2, float(y["after"]["chi2"])))
        self.assertTrue(close(r.improved_heldout_rms, float(y["after"]["heldout_rms_z"])))
        self.assertEqual([c.name for c in r.candidates], [c["name"] for c in y["candidates"]])
        for mc, yc in zip(r.candidates, y["candidates"]):
            self.assertEqual(mc.status, yc["status"])
            self.assertEqual(mc.why, yc["why"])
            self.assertTrue(close(mc.screening_gain, float(yc["screening_gain"])), mc.name)
            if mc.fitted:
                self.assertTrue(close(mc.strength, float(yc["strength"])), mc.name)
                self.assertTrue(close(mc.aic, float(yc["aic"])), mc.name)
                self.assertTrue(close(mc.heldout_rms, float(yc["heldout_rms_z"])), mc.name)
        self.assertEqual(r.runs, int(y["runs"]))
        self.assertEqual(r.failed_runs, int(y["failed_runs"]))

        # Against the concealed label: the mechanism switched on is named (inside its range), the
        # loser says why, and the held-out error falls. The strength itself is poorly determined
        # in a 210-sphere cell (0.3-0.4 for the truth 0.25 in trial runs), so it is not asserted.
        self.assertEqual(r.verdict, TRUTH[0], r.conclusion)
        self.assertEqual(r.winner, TRUTH[0])
        self.assertEqual(r.candidates[0].name, TRUTH[0])
        self.assertEqual(r.candidates[0].status, "winner")
        self.assertTrue(r.winner_parameter.startswith("rolling_friction"), r.winner_parameter)
        self.assertGreater(r.winner_value, 0.0)
        self.assertLessEqual(r.winner_value, 0.6 + 1e-9)
        self.assertEqual(len(r.candidates), len(CANDIDATES))
        self.assertNotEqual(r.candidates[1].why, "")
        self.assertLess(r.baseline_p_value, 0.01)
        self.assertLess(r.improved_heldout_rms, r.baseline_heldout_rms)
        self.assertEqual(len(r.before), len(r.after))
        self.assertGreater(len(r.before), 0)
        self.assertEqual(r.material_yaml, os.path.join(out, "material.yaml"))
        for f in ("report.md", "result.yaml", "residuals.csv", "candidates.csv", "material.yaml"):
            self.assertTrue(os.path.isfile(os.path.join(out, f)), f)
        with open(r.material_yaml) as f:
            material = yaml.safe_load(f)
        self.assertEqual(material["contact"]["rolling"], "epsd2")
        self.assertTrue(close(float(material["particle_particle"]["rolling_friction"]), r.winner_value))

        # The latched topic carries the same result, to a subscriber that comes after it.
        late = Collector("results")
        sub = rospy.Subscriber("/mismatch/result", MismatchResult, late.add("results"))
        m = late.wait("results", lambda m: m.run_id == r.run_id, 10)
        sub.unregister()
        self.assertIsNotNone(m, "result not latched on /mismatch/result")
        self.assertEqual(m.winner, r.winner)
        self.assertEqual(m.conclusion, r.conclusion)
        self.assertEqual(m.winner_value, r.winner_value)
        self.assertEqual(m.improved_heldout_rms, r.improved_heldout_rms)
        self.assertEqual([c.name for c in m.candidates], [c.name for c in r.candidates])
        done = self.c.wait("progress", lambda m: m.run_id == r.run_id and m.phase == "done", 5)
        self.assertIsNotNone(done, "no final progress")
        phases = {p.phase for p in self.c.progress if p.run_id == r.run_id}
        for phase in ("baseline design", "screening (2 candidates)", "verdict"):
            self.assertIn(phase, phases)

    def test_03_angle_of_repose_set(self):
        """An angle-of-repose set through the service: the AoR protocol, the concealed mechanism named."""
        out = os.path.join(self.tmp, "aor_report")
        req = self.request(recordings=self.aor_set, baseline=AOR_BASELINE, candidates=list(AOR_CANDIDATES),
                           config_yaml=self.aor_protocol, parameter_names=[], parameter_values=[], out_dir=out)
        res = self.explain(req)
        self.assertTrue(res.success, res.message)
        r = res.result
        self.assertEqual(len(r.before), 6)
        self.assertEqual({b.observable for b in r.before}, {"angle_of_repose_deg"})
        self.assertLess(r.baseline_p_value, 0.01)
        self.assertEqual(r.verdict, AOR_TRUTH[0], r.conclusion)
        self.assertTrue(r.winner_parameter.startswith("rolling_friction"), r.winner_parameter)
        self.assertLess(r.improved_heldout_rms, r.baseline_heldout_rms)
        for f in ("report.md", "result.yaml", "residuals.csv", "curves.csv", "material.yaml"):
            self.assertTrue(os.path.isfile(os.path.join(out, f)), f)
        with open(os.path.join(out, "result.yaml")) as f:
            self.assertEqual(yaml.safe_load(f)["protocol"], "angle_of_repose")

    def test_04_still_serving(self):
        self.call_fast(self.request(recordings=""), "recordings")


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_explain_services", TestExplainServices, sys.argv)
