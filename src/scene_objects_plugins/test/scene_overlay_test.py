#!/usr/bin/env python3
"""Rostest: the operator's views of the behavior scene and their edits, on the real simulator. The scene's state
(<executor>/scene/state, behavior_msgs/SceneState) must list each object in ~objects ready with
its type and frame, and a stable persistent detection of each class in ~stable_classes; the
overlay (~overlay_topic) must come for camera images with the image's size and stamp, bgr8, and
tint at least ~min_tinted of the pixels under every detection's mask of that image, draw each
object's frame where tf2 and the camera's intrinsics project it (its axes in pure red, green or
blue next to the projected origin), and leave the image's pixels away from every box as they were. The overlay
is saved as a test artifact (~artifact, default test_results/scene_objects_plugins/scene_overlay.png)
for a person to look at. Waits on
conditions with a wall-clock ~timeout, never sleeps. A selected goal published as a behavior panel
does (a sphere on an object's frame) is drawn as a circle where it projects. Operators' edits (<executor>/scene/edit):
freeze and unfreeze show in the state, a setup and delete of a new object too; an unknown type,
fields that are not JSON, an unknown operation and deleting a missing object are refused with the
reason and change nothing.
"""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from behavior_msgs.msg import DetectionArray, SceneState
from behavior_msgs.srv import EditScene, EditSceneRequest
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray
import tf2_ros


class SceneOverlay(unittest.TestCase):
    def setUp(self):
        self.objects = rospy.get_param("~objects")  # {name: type}
        self.stable_classes = rospy.get_param("~stable_classes", [])
        self.min_tinted = rospy.get_param("~min_tinted", 0.8)
        self.timeout = rospy.get_param("~timeout", 120.0)
        self.cond = threading.Condition()
        self.state = None
        self.images, self.overlays, self.detections = {}, {}, {}  # stamp -> message(s)
        executor = rospy.get_param("~executor", "/behavior_executor")
        rospy.Subscriber(executor + "/scene/state", SceneState, self.on_state, queue_size=2)
        rospy.wait_for_service(executor + "/scene/edit", self.timeout)
        self.edit_service = rospy.ServiceProxy(executor + "/scene/edit", EditScene)
        rospy.Subscriber("/head_camera/color/image_raw", Image, self.keep(self.images), queue_size=5)
        rospy.Subscriber(rospy.get_param("~overlay_topic", "/head_camera/overlay"), Image, self.keep(self.overlays),
                         queue_size=5)
        self.camera_info = None
        rospy.Subscriber("/head_camera/color/camera_info", CameraInfo, self.on_camera_info, queue_size=1)
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        for topic in rospy.get_param("~detection_topics", ["/head_camera/detections"]):
            rospy.Subscriber(topic, DetectionArray, self.on_detections, queue_size=10)

    def keep(self, into):
        def store(message):
            with self.cond:
                into[message.header.stamp] = message
                while len(into) > 30:
                    del into[min(into)]
                self.cond.notify_all()
        return store

    def on_state(self, message):
        with self.cond:
            self.state = message
            self.cond.notify_all()

    def on_camera_info(self, message):
        with self.cond:
            self.camera_info = message

    def on_detections(self, message):
        with self.cond:
            self.detections.setdefault(message.header.stamp, []).extend(message.detections)
            self.cond.notify_all()

    def wait_for(self, what, condition):
        deadline = time.monotonic() + self.timeout
        with self.cond:
            while not condition():
                left = deadline - time.monotonic()
                if left <= 0 or rospy.is_shutdown():
                    self.fail("timed out after %.0f s waiting for %s" % (self.timeout, what))
                self.cond.wait(min(left, 0.5))

    def objects_ready(self):
        if self.state is None:
            return False
        ready = {o.name: o for o in self.state.objects if o.ready}
        stable = {d.class_name for d in self.state.detections if d.stable}
        return all(name in ready for name in self.objects) and all(c in stable for c in self.stable_classes)

    def edit(self, operation, name="", kind="", fields=""):
        return self.edit_service(EditSceneRequest(operation=operation, object_name=name, object_type=kind,
                                                  fields_json=fields))

    def object_named(self, name):  # under the lock
        return next((o for o in self.state.objects if o.name == name), None) if self.state else None

    def test_operator_edits_are_validated_and_seen(self):
        self.wait_for("objects %s ready" % list(self.objects), self.objects_ready)
        reply = self.edit("freeze", "yellow_ball")
        self.assertTrue(reply.success, reply.message)
        self.wait_for("yellow_ball frozen", lambda: self.object_named("yellow_ball").frozen)
        self.assertTrue(self.edit("unfreeze", "yellow_ball").success)
        self.wait_for("yellow_ball live again", lambda: not self.object_named("yellow_ball").frozen)
        reply = self.edit("setup", "any_yellow", "DetectedObject", '{"detectionClass": "sports_ball/yellow"}')
        self.assertTrue(reply.success, reply.message)
        self.wait_for("any_yellow in the state", lambda: self.object_named("any_yellow") is not None)
        self.assertTrue(self.edit("delete", "any_yellow").success)
        self.wait_for("any_yellow gone", lambda: self.object_named("any_yellow") is None)
        for request, says in ((("setup", "x", "NoSuchType", "{}"), "unknown scene object type 'NoSuchType'"),
                              (("setup", "y", "DetectedObject", "{not json"), "not a JSON object"),
                              (("delete", "nothing"), "nothing"),
                              (("explode", "yellow_ball"), "unknown scene edit 'explode'")):
            with self.cond:
                before = [(o.name, o.type, o.frozen) for o in self.state.objects]
            reply = self.edit(*request)
            self.assertFalse(reply.success, request)
            self.assertIn(says, reply.message)
            with self.cond:
                after = [(o.name, o.type, o.frozen) for o in self.state.objects]
            self.assertEqual(after, before, "a refused %s changed the scene" % (request,))

    def test_state_lists_the_objects_and_the_overlay_draws_the_detections(self):
        self.wait_for("objects %s ready and stable %s in the scene state" % (list(self.objects), self.stable_classes),
                      self.objects_ready)
        with self.cond:
            by_name = {o.name: o for o in self.state.objects}
            for name, kind in self.objects.items():
                self.assertEqual(by_name[name].type, kind)
                self.assertEqual(by_name[name].frame_id, "scene/" + name)
                self.assertGreaterEqual(by_name[name].age, 0.0)
            ids = [d.id for d in self.state.detections]
            self.assertEqual(len(ids), len(set(ids)), "persistent detection ids repeat")

        def matched():  # an image, its overlay and detections with masks, same stamp
            return any(s in self.images and any(d.mask.data for d in self.detections.get(s, []))
                       for s in self.overlays)
        self.wait_for("an overlay of an image with detections", matched)
        with self.cond:
            stamp = max(s for s in self.overlays if s in self.images and
                        any(d.mask.data for d in self.detections.get(s, [])))
            image, overlay, detections = self.images[stamp], self.overlays[stamp], self.detections[stamp]
        self.assertEqual((overlay.width, overlay.height), (image.width, image.height))
        self.assertEqual(overlay.encoding, "bgr8")
        rgb = image.encoding == "rgb8"

        def pixel(message, x, y, swap):
            i = y * message.step + 3 * x
            p = message.data[i:i + 3]
            return (p[2], p[1], p[0]) if swap else tuple(p)
        boxes = []
        for d in detections:
            box = d.box
            boxes.append((box.x_offset, box.y_offset, box.width, box.height))
            if not d.mask.data:
                continue
            under = tinted = 0
            for my in range(2, box.height - 2):  # inside the box outline
                for mx in range(2, box.width - 2):
                    if not d.mask.data[my * d.mask.step + mx]:
                        continue
                    x, y = box.x_offset + mx, box.y_offset + my
                    if x >= image.width or y >= image.height:
                        continue
                    under += 1
                    tinted += pixel(overlay, x, y, False) != pixel(image, x, y, rgb)
            if under:
                self.assertGreaterEqual(tinted / under, self.min_tinted,
                                        "%s: %d of %d mask pixels tinted" % (d.class_name, tinted, under))
        self.save_artifact(overlay)
        # Each object's frame: its axes' pure red, green or blue within 12 px of where its origin projects
        # (one axis may point at the camera and project to a dot).
        with self.cond:
            k = self.camera_info.K if self.camera_info else None
        self.assertIsNotNone(k, "no camera_info")
        for name in self.objects:
            t = self.tf_buffer.lookup_transform(image.header.frame_id, "scene/" + name, rospy.Time(0),
                                                rospy.Duration(5.0)).transform.translation
            self.assertGreater(t.z, 0.1, "%s is not in front of the camera" % name)
            u, v = int(round(k[2] + k[0] * t.x / t.z)), int(round(k[5] + k[4] * t.y / t.z))
            red = [(x, y) for y in range(max(0, v - 12), min(image.height, v + 13))
                   for x in range(max(0, u - 12), min(image.width, u + 13)) if pixel(overlay, x, y, False) in ((0, 0, 255), (0, 255, 0), (255, 0, 0))]
            self.assertGreaterEqual(len(red), 2, "no frame axes drawn for %s near pixel (%d, %d)" % (name, u, v))
        # The image's bottom row, away from the boxes (labels sit above them): as it came.
        y = image.height - 1
        untouched = [x for x in range(image.width)
                     if not any(bx - 2 <= x <= bx + bw + 2 and by - 2 <= y <= by + bh + 14 for bx, by, bw, bh in boxes)]
        changed = [x for x in untouched if pixel(overlay, x, y, False) != pixel(image, x, y, rgb)]
        self.assertLess(len(changed), max(3, len(untouched) // 10),
                        "%d of %d bottom-row pixels away from the boxes changed" % (len(changed), len(untouched)))


    def test_the_selected_goal_is_drawn_where_it_projects(self):
        """What a behavior panel publishes for its selected node (DELETEALL, then the node's markers)
        appears in the overlay: a 20 cm sphere on the yellow ball's frame as a magenta circle about
        where the frame projects, hollow, with its label."""
        self.wait_for("objects %s ready" % list(self.objects), self.objects_ready)
        goal = MarkerArray()
        goal.markers.append(Marker(action=Marker.DELETEALL))
        sphere = Marker(ns="selected", id=0, type=Marker.SPHERE, action=Marker.ADD)
        sphere.header.frame_id = "scene/yellow_ball"
        sphere.pose.orientation.w = 1.0
        sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.2
        sphere.color = ColorRGBA(1.0, 0.0, 1.0, 0.35)
        label = Marker(ns="selected", id=1, type=Marker.TEXT_VIEW_FACING, action=Marker.ADD, text="SelectedGoal")
        label.header.frame_id = "scene/yellow_ball"
        label.pose.orientation.w = 1.0
        label.scale.z = 0.05
        label.color = ColorRGBA(1.0, 0.0, 1.0, 1.0)
        goal.markers += [sphere, label]
        publisher = rospy.Publisher(rospy.get_param("~selected_goal_topic", "/behavior_selected_goal"), MarkerArray,
                                    queue_size=1, latch=True)
        sent = rospy.Time.now()
        publisher.publish(goal)
        with self.cond:
            self.overlays.clear()
        # An overlay of an image taken a second after the goal was sent: the node has it by then.
        self.wait_for("an overlay after the selected goal", lambda: any(s > sent + rospy.Duration(1.0) for s in self.overlays))
        with self.cond:
            stamp = max(self.overlays)
            overlay = self.overlays[stamp]
            k = self.camera_info.K
        t = self.tf_buffer.lookup_transform(overlay.header.frame_id, "scene/yellow_ball", stamp,
                                            rospy.Duration(5.0)).transform.translation
        u, v = k[2] + k[0] * t.x / t.z, k[5] + k[4] * t.y / t.z
        radius = k[0] * 0.1 / t.z

        def magenta(x, y):
            i = y * overlay.step + 3 * x
            b, g, r = overlay.data[i:i + 3]
            return b > 150 and r > 150 and g < 100
        ring = inside = 0
        for y in range(max(0, int(v - radius - 4)), min(overlay.height, int(v + radius + 5))):
            for x in range(max(0, int(u - radius - 4)), min(overlay.width, int(u + radius + 5))):
                if not magenta(x, y):
                    continue
                d = ((x - u) ** 2 + (y - v) ** 2) ** 0.5
                ring += abs(d - radius) <= 2.5
                inside += d < radius - 3
        self.save_artifact(overlay, "scene_overlay_selected_goal.png")
        self.assertGreaterEqual(ring, int(2 * radius), "%d magenta pixels on the %.1f px circle about (%.0f, %.0f)"
                                % (ring, radius, u, v))
        self.assertLess(inside, ring // 4, "the circle is filled: %d magenta pixels inside it" % inside)
        publisher.publish(MarkerArray(markers=[Marker(action=Marker.DELETEALL)]))

    def save_artifact(self, overlay, name=None):  # name: another file beside ~artifact
        path = rospy.get_param("~artifact", os.path.join(os.environ.get("ROS_HOME", os.path.expanduser("~/.ros")),
                                                         "test_results", "scene_objects_plugins", "scene_overlay.png"))
        if name:
            path = os.path.join(os.path.dirname(path), name)
        import matplotlib  # python3-matplotlib (config/debian-packages.txt)
        matplotlib.use("Agg")
        import matplotlib.image
        import numpy
        os.makedirs(os.path.dirname(path), exist_ok=True)
        rows = numpy.frombuffer(bytes(overlay.data), numpy.uint8).reshape(overlay.height, overlay.step)
        bgr = rows[:, :overlay.width * 3].reshape(overlay.height, overlay.width, 3)
        matplotlib.image.imsave(path, numpy.ascontiguousarray(bgr[:, :, ::-1]))
        rospy.loginfo("scene_overlay_test: overlay saved to %s", path)


if __name__ == "__main__":
    rospy.init_node("scene_overlay_test")
    rostest.rosrun("scene_objects_plugins", "scene_overlay", SceneOverlay, sys.argv)
