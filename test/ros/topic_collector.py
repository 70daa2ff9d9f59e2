"""The rostest scripts' message collector: one list per named topic, filled by subscriber
callbacks, and a wait for the first message that satisfies a predicate."""
import threading
import time

import rospy


class Collector:
    def __init__(self, *names):
        self.lock = threading.Lock()
        for name in names:
            setattr(self, name, [])

    def add(self, name):
        """A subscriber callback that appends to the list `name`."""
        def cb(msg):
            with self.lock:
                getattr(self, name).append(msg)
        return cb

    def wait(self, name, pred, timeout):
        """The first message of `name` for which pred is true, waiting up to timeout s; None if none."""
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                for m in getattr(self, name):
                    if pred(m):
                        return m
            time.sleep(0.1)
        return None
