#!/usr/bin/python3
"""rostest of launch/terrain.launch (terrain_node) on config/beds/test_tiny.yaml.

Asserts, in this order (unittest runs the tests by name):
  01 bad requests that need no bed are answered at once (while the start-up bed may still be
     prepared) with success: false and a message naming the field: a missing description file, a
     negative bin size, a missing material file, a malformed material file (named with its key), an
     unknown gravity, a missing bed file, a save path that is not .yaml, the plate-sinkage and shear
     requests' fields
  02 the start-up bed is published: ~bed_stats (latched) with a plausible porosity and density
     (grain mass / volume against the material density times 1 - porosity), ~initial_height_map
     whose own mean is the stats' surface mean, ~grains as PointCloud2 with depth and speed fields and
     every grain inside the bin, ~walls (floor and four sides), ~surface, the map -> bed transform,
     progress messages of the preparation
  03 save -> load gives the same grains; reset answers; a too-shallow bed, a wrong expected material
     hash, a bed whose material file changed since and a bed file with a checkpoint that is not its
     own are each refused naming what does not match, and the node keeps its bed
  04 the node still answers after all that
"""
import math
import os
import shutil
import struct
import sys
import tempfile
import time
import unittest

import rospy
import rostest
import yaml
from regolith.msg import BedStatistics, Progress, SurfaceHeightMap
from regolith.srv import (CreateBed, CreateBedRequest, LoadBed, LoadBedRequest, ResetBed, RunPlateSinkage,
                          RunPlateSinkageRequest, RunShear, RunShearRequest, SaveBed, SaveBedRequest)
from sensor_msgs.msg import PointCloud2
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray
from topic_collector import Collector

PKG_ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
TINY = os.path.join(PKG_ROOT, "config", "beds", "test_tiny.yaml")
MATERIAL = os.path.join(PKG_ROOT, "config", "materials", "fjs1_calibrated.yaml")
NS = "/terrain_node/"


def cloud_points(msg):
    names = [f.name for f in msg.fields]
    n = msg.width * msg.height
    vals = struct.unpack("<%df" % (n * len(names)), bytes(msg.data))
    return names, [vals[i * len(names):(i + 1) * len(names)] for i in range(n)]


class TestTerrainServices(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_terrain_services", anonymous=True)
        cls.c = Collector("stats", "initial", "grains", "walls", "surface", "progress", "tf_static")
        rospy.Subscriber(NS + "bed_stats", BedStatistics, cls.c.add("stats"))
        rospy.Subscriber(NS + "initial_height_map", SurfaceHeightMap, cls.c.add("initial"))
        rospy.Subscriber(NS + "grains", PointCloud2, cls.c.add("grains"))
        rospy.Subscriber(NS + "walls", MarkerArray, cls.c.add("walls"))
        rospy.Subscriber(NS + "surface", Marker, cls.c.add("surface"))
        rospy.Subscriber(NS + "progress", Progress, cls.c.add("progress"))
        for s in ("create_bed", "load_bed", "save_bed", "reset_bed", "run_plate_sinkage", "run_shear"):
            rospy.wait_for_service(NS + s, timeout=60)
        cls.create = rospy.ServiceProxy(NS + "create_bed", CreateBed)
        cls.load = rospy.ServiceProxy(NS + "load_bed", LoadBed)
        cls.save = rospy.ServiceProxy(NS + "save_bed", SaveBed)
        cls.reset = rospy.ServiceProxy(NS + "reset_bed", ResetBed)
        cls.plate = rospy.ServiceProxy(NS + "run_plate_sinkage", RunPlateSinkage)
        cls.shear = rospy.ServiceProxy(NS + "run_shear", RunShear)
        cls.tmp = tempfile.mkdtemp(prefix="regolith_terrain_rostest_")
        rospy.Subscriber("/tf_static", TFMessage, cls.c.add("tf_static"))

    def write_description(self, name, **edits):
        """test_tiny.yaml with top-level / bin edits, written to the temp folder (material absolute)."""
        with open(TINY) as f:
            d = yaml.safe_load(f)
        d["material"] = MATERIAL
        for k, v in edits.items():
            if k in ("length", "width", "depth"):
                d["bin"][k] = v
            else:
                d[k] = v
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            yaml.safe_dump(d, f)
        return path

    def refused(self, proxy, req, *needles, limit=None):
        t0 = time.time()
        res = proxy(req)
        dt = time.time() - t0
        self.assertFalse(res.success, "accepted a bad request: %s" % res.message)
        for n in needles:
            self.assertIn(n, res.message)
        if limit is not None:
            self.assertLess(dt, limit, "a bad request took %.1f s to answer" % dt)
        return res

    def wait_stats(self):
        m = self.c.wait("stats", lambda m: m.particles > 0, 150)
        self.assertIsNotNone(m, "no ~bed_stats of the start-up bed")
        return m

    def test_01_bad_requests_named_at_once(self):
        self.refused(self.create, CreateBedRequest(description_file="/nonexistent/bed.yaml"),
                     "description_file", "not found", limit=5)
        res = self.refused(self.create, CreateBedRequest(description_file=self.write_description("neg.yaml", length=-0.06)),
                           "description_file", "bin.length", limit=5)
        self.assertIn("neg.yaml", res.message)
        self.refused(self.create, CreateBedRequest(material_file="/nonexistent/material.yaml"),
                     "material_file", "not found", limit=5)
        with open(MATERIAL) as f:
            text = f.read()
        bad = os.path.join(self.tmp, "bad_material.yaml")
        with open(bad, "w") as f:
            f.write(text.replace("  density: 2900", "  density: -2900", 1))
        self.refused(self.create, CreateBedRequest(material_file=bad), "material_file", "bad_material.yaml",
                     "density", limit=5)
        self.refused(self.create, CreateBedRequest(gravity="jupiter"), "gravity", limit=5)
        self.refused(self.load, LoadBedRequest(path="/nonexistent/bed.yaml"), "path", "not found", limit=5)
        self.refused(self.load, LoadBedRequest(path=""), "path", limit=5)
        self.refused(self.plate, RunPlateSinkageRequest(plate_sizes_m=[0.01, -0.02]), "plate_sizes_m[1]", limit=5)
        self.refused(self.plate, RunPlateSinkageRequest(speed_m_s=float("nan")), "speed_m_s", limit=5)
        self.refused(self.plate, RunPlateSinkageRequest(config_file="/nonexistent.yaml"), "config_file", limit=5)
        self.refused(self.shear, RunShearRequest(normal_pressures_pa=[float("inf")]), "normal_pressures_pa[0]", limit=5)

    def test_02_startup_bed_published(self):
        s = self.wait_stats()
        self.assertEqual(s.header.frame_id, "bed")
        self.assertGreater(s.particles, 200)
        self.assertEqual(s.grains, s.particles)  # a bed of spheres
        self.assertTrue(0.3 < s.porosity < 0.6, s.porosity)
        # bulk density = (1 - porosity) x grain density: the material's own density, read here
        with open(MATERIAL) as f:
            rho = float(yaml.safe_load(f)["material"]["density"])
        self.assertAlmostEqual(s.bulk_density_kg_m3, (1 - s.porosity) * rho, delta=0.01 * rho)
        with open(TINY) as f:
            tiny_bin = yaml.safe_load(f)["bin"]
        self.assertAlmostEqual(s.length_m, tiny_bin["length"])
        self.assertAlmostEqual(s.width_m, tiny_bin["width"])
        self.assertAlmostEqual(s.depth_m, tiny_bin["depth"])
        self.assertTrue(0.5 * s.depth_m < s.surface_mean_m < 1.5 * s.depth_m, s.surface_mean_m)
        self.assertEqual(len(s.material_hash), 16)

        h = self.c.wait("initial", lambda m: m.nx > 0, 30)
        self.assertIsNotNone(h, "no ~initial_height_map")
        self.assertEqual(len(h.heights_m), h.nx * h.ny)
        finite = [z for z in h.heights_m if math.isfinite(z)]
        self.assertGreater(len(finite), 0.9 * len(h.heights_m))
        self.assertAlmostEqual(sum(finite) / len(finite), h.mean_m, delta=1e-6)
        self.assertAlmostEqual(h.mean_m, s.surface_mean_m, delta=0.25 * s.surface_std_m + 1e-4)

        g = self.c.wait("grains", lambda m: m.width > 0, 30)
        self.assertIsNotNone(g, "no ~grains")
        names, pts = cloud_points(g)
        for f in ("x", "y", "z", "radius", "depth", "speed"):
            self.assertIn(f, names)
        ix, iy, iz, ir, idp = (names.index(k) for k in ("x", "y", "z", "radius", "depth"))
        for p in pts:
            self.assertTrue(-1e-4 <= p[ix] <= s.length_m + 1e-4 and abs(p[iy]) <= s.width_m / 2 + 1e-4, p)
            self.assertTrue(0 < p[iz] < 2 * s.depth_m, p)
        # depth of a grain = initial surface over it - its top: the deepest lie about a bed deep
        self.assertGreater(max(p[idp] for p in pts), 0.5 * s.depth_m)

        w = self.c.wait("walls", lambda m: len(m.markers) >= 5, 30)
        self.assertIsNotNone(w, "no ~walls with floor and four sides")
        self.assertIsNotNone(self.c.wait("surface", lambda m: len(m.points) > 0, 30), "no ~surface marker")
        t = self.c.wait("tf_static", lambda m: any(x.header.frame_id == "map" and x.child_frame_id == "bed"
                                                   for x in m.transforms), 10)
        self.assertIsNotNone(t, "no static map -> bed transform")
        phases = {m.phase for m in self.c.progress}
        self.assertTrue({"pluviation", "settling"} <= phases, phases)

    def test_03_save_load_reset_and_mismatches(self):
        self.wait_stats()
        a = os.path.join(self.tmp, "a.yaml")
        res = self.save(SaveBedRequest(path=a))
        self.assertTrue(res.success, res.message)
        self.assertTrue(os.path.isfile(a))
        self.refused(self.save, SaveBedRequest(path=os.path.join(self.tmp, "a.bed")), "path", ".yaml")
        before = res.stats
        res = self.load(LoadBedRequest(path=a))
        self.assertTrue(res.success, res.message)
        self.assertEqual(res.stats.particles, before.particles)
        self.assertEqual(res.stats.porosity, before.porosity)
        self.assertEqual(res.stats.material_hash, before.material_hash)
        res = self.reset()
        self.assertTrue(res.success, res.message)
        self.assertEqual(res.stats.particles, before.particles)

        self.refused(self.load, LoadBedRequest(path=a, expected_material_hash="0123456789abcdef"),
                     "expected_material_hash", before.material_hash)
        # too shallow: a bin 5 mm deep holds fewer than 4 diameters of 2.5-3.5 mm grains
        self.refused(self.create, CreateBedRequest(description_file=self.write_description("shallow.yaml", depth=0.005)),
                     "bin.depth")
        # a bed whose material file changed since it was saved: a's bed file naming a copy of its
        # material with one line added (the copy hashes differently)
        mat = os.path.join(self.tmp, "material_copy.yaml")
        with open(MATERIAL) as f:
            text = f.read()
        with open(mat, "w") as f:
            f.write(text + "# edited after the bed was saved\n")
        with open(a) as f:
            bed = yaml.safe_load(f)
        self.assertEqual(bed["material"]["hash"], before.material_hash)
        bed["material"]["file"] = mat
        bed["material"]["relative_to"] = "absolute"
        d = os.path.join(self.tmp, "d.yaml")
        with open(d, "w") as f:
            yaml.safe_dump(bed, f)
        self.assertEqual(bed["checkpoint"]["file"], "a.ckpt")  # beside d.yaml: a's own checkpoint
        self.refused(self.load, LoadBedRequest(path=d), "path", "material.hash")
        # a bed file whose checkpoint is not the one it was saved with (one byte changed)
        with open(a) as f:
            bed = yaml.safe_load(f)
        bed["checkpoint"]["file"] = "c.ckpt"
        c = os.path.join(self.tmp, "c.yaml")
        with open(c, "w") as f:
            yaml.safe_dump(bed, f)
        with open(a[:-5] + ".ckpt", "rb") as f:
            blob = bytearray(f.read())
        blob[len(blob) // 2] ^= 0xFF
        with open(os.path.join(self.tmp, "c.ckpt"), "wb") as f:
            f.write(bytes(blob))
        self.refused(self.load, LoadBedRequest(path=c), "path", "checkpoint")
        # the node kept its bed through the refusals
        res = self.reset()
        self.assertTrue(res.success, res.message)

    def test_04_still_serving(self):
        res = self.load(LoadBedRequest(path=os.path.join(self.tmp, "a.yaml")))
        self.assertTrue(res.success, res.message)
        self.refused(self.create, CreateBedRequest(description_file="/nonexistent/bed.yaml"), "description_file")


if __name__ == "__main__":
    rostest.rosrun("regolith", "test_terrain_services", TestTerrainServices, sys.argv)
