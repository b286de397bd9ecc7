#!/usr/bin/env python3
"""Writes humanoid.urdf: a plain-URDF humanoid patterned on IHMC's Alex.

About 1.7 m and 70 kg; 29 body DOF (2 x 6 legs, 3 spine, 2 x 7 arms), 2 neck joints, and two
6-DOF five-finger hands (thumb rotation and flexion, one flexion per finger, as on the Ability
Hand). Inertias are those of the collision primitives with each link's mass, so masses and
inertias stay consistent when a dimension changes here. Every link frame sits at its parent joint
with identity rotation (joint origins carry only translation), which keeps the model easy to
read and to load into Bullet. A ZED X Mini-like stereo pair (50 mm baseline) sits on the head.

Run:  python3 generate_humanoid_urdf.py > humanoid.urdf
"""
import math
import sys

out = []


def emit(s):
    out.append(s)


def fmt(*v):
    return " ".join("%.6g" % x for x in v)


def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12, m * (sx * sx + sz * sz) / 12, m * (sx * sx + sy * sy) / 12)


def cyl_inertia(m, r, h, axis):
    # axis: index of the cylinder axis in the link frame (URDF cylinders lie along z; we rotate)
    a = m * r * r / 2
    b = m * (3 * r * r + h * h) / 12
    i = [b, b, b]
    i[axis] = a
    return tuple(i)


def sphere_inertia(m, r):
    v = 2 * m * r * r / 5
    return (v, v, v)


# A link: name, mass, com (x,y,z), geometry list [(kind, dims, xyz, rpy)], color.
def link(name, mass, com, shapes, inertia, color="grey"):
    emit('  <link name="%s">' % name)
    if mass > 0:
        emit('    <inertial>')
        emit('      <origin xyz="%s" rpy="0 0 0"/>' % fmt(*com))
        emit('      <mass value="%.6g"/>' % mass)
        ixx, iyy, izz = inertia
        emit('      <inertia ixx="%.6g" ixy="0" ixz="0" iyy="%.6g" iyz="0" izz="%.6g"/>' % (ixx, iyy, izz))
        emit('    </inertial>')
    for kind, dims, xyz, rpy in shapes:
        if kind == "box":
            g = '<box size="%s"/>' % fmt(*dims)
        elif kind == "cylinder":
            g = '<cylinder radius="%.6g" length="%.6g"/>' % dims
        else:
            g = '<sphere radius="%.6g"/>' % dims[0]
        for tag in ("visual", "collision"):
            emit('    <%s>' % tag)
            emit('      <origin xyz="%s" rpy="%s"/>' % (fmt(*xyz), fmt(*rpy)))
            emit('      <geometry>%s</geometry>' % g)
            if tag == "visual":
                emit('      <material name="%s"/>' % color)
            emit('    </%s>' % tag)
    emit('  </link>')


def joint(name, parent, child, xyz, axis=None, lower=0, upper=0, effort=0, velocity=0, damping=0.0,
          kind="revolute", rpy=(0, 0, 0)):
    emit('  <joint name="%s" type="%s">' % (name, kind))
    emit('    <parent link="%s"/>' % parent)
    emit('    <child link="%s"/>' % child)
    emit('    <origin xyz="%s" rpy="%s"/>' % (fmt(*xyz), fmt(*rpy)))
    if kind == "revolute":
        emit('    <axis xyz="%s"/>' % fmt(*axis))
        emit('    <limit lower="%.6g" upper="%.6g" effort="%.6g" velocity="%.6g"/>' % (lower, upper, effort, velocity))
        emit('    <dynamics damping="%.6g" friction="0"/>' % damping)
    emit('  </joint>')


def rad(d):
    return math.radians(d)


X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
CYL_X = (0, math.pi / 2, 0)  # rotates a URDF cylinder (z) onto x
CYL_Y = (math.pi / 2, 0, 0)  # onto y
small = lambda m, r=0.04: sphere_inertia(m, r)  # compact actuator links


def leg(side, s):
    """s = +1 left, -1 right. Hip at pelvis (0, 0.09 s, -0.08)."""
    p = side + "_"
    joint(p + "hip_yaw", "pelvis", p + "hip_yaw_link", (0, 0.09 * s, -0.07), Z, rad(-40), rad(40), 120, 8, 0.5)
    link(p + "hip_yaw_link", 1.5, (0, 0, -0.04), [("cylinder", (0.045, 0.05), (0, 0, -0.025), (0, 0, 0))], small(1.5), "dark")
    joint(p + "hip_roll", p + "hip_yaw_link", p + "hip_roll_link", (0, 0, -0.05), X,
          rad(-25 if s > 0 else -45), rad(45 if s > 0 else 25), 150, 8, 0.5)
    link(p + "hip_roll_link", 1.5, (0, 0, 0), [("sphere", (0.06,), (0, 0, 0), (0, 0, 0))], small(1.5), "dark")
    joint(p + "hip_pitch", p + "hip_roll_link", p + "thigh", (0, 0, 0), Y, rad(-120), rad(30), 180, 8, 0.5)
    link(p + "thigh", 6.0, (0, 0, -0.2), [("cylinder", (0.065, 0.36), (0, 0, -0.2), (0, 0, 0))],
         cyl_inertia(6.0, 0.065, 0.4, 2), "dark")
    joint(p + "knee", p + "thigh", p + "shin", (0, 0, -0.42), Y, rad(0), rad(140), 200, 10, 0.5)
    link(p + "shin", 3.5, (0, 0, -0.19), [("cylinder", (0.05, 0.36), (0, 0, -0.2), (0, 0, 0)),
                                          ("sphere", (0.055,), (0, 0, 0), (0, 0, 0))],
         cyl_inertia(3.5, 0.05, 0.4, 2), "dark")
    joint(p + "ankle_pitch", p + "shin", p + "ankle_link", (0, 0, -0.42), Y, rad(-45), rad(40), 100, 10, 0.3)
    link(p + "ankle_link", 0.5, (0, 0, 0), [("sphere", (0.04,), (0, 0, 0), (0, 0, 0))], small(0.5, 0.03), "dark")
    joint(p + "ankle_roll", p + "ankle_link", p + "foot", (0, 0, 0), X, rad(-25), rad(25), 60, 10, 0.3)
    # Sole is 8 cm below the ankle axis; the box is the contact surface.
    link(p + "foot", 1.2, (0.03, 0, -0.055), [("box", (0.24, 0.11, 0.05), (0.03, 0, -0.055), (0, 0, 0))],
         box_inertia(1.2, 0.24, 0.11, 0.05), "dark")
    joint(p + "sole", p + "foot", p + "sole_frame", (0, 0, -0.08), kind="fixed")
    link(p + "sole_frame", 0, None, [], None)


def hand(side, s, parent):
    """Ability-Hand-like: palm on the wrist roll link, fingers curl about x toward the palm."""
    p = side + "_"
    # Finger bases along the palm's lower edge (palm extends down -z from the wrist).
    fingers = [("index", 0.035), ("middle", 0.012), ("ring", -0.011), ("pinky", -0.032)]
    for name, x in fingers:
        length = 0.075 if name in ("index", "middle") else 0.065
        j = p + name + "_flex"
        joint(j, parent, p + name + "_link", (x, 0.0, -0.12), (-1, 0, 0) if s > 0 else X, 0, rad(100), 0.6, 8, 0.002)
        link(p + name + "_link", 0.02, (0, 0, -length / 2),
             [("box", (0.017, 0.017, length), (0, 0, -length / 2), (0, 0, 0))],
             box_inertia(0.02, 0.017, 0.017, length), "light")
    joint(p + "thumb_rotation", parent, p + "thumb_base", (0.03, -0.022 * s, -0.045), Z if s > 0 else (0, 0, -1),
          rad(-10), rad(100), 0.6, 8, 0.002)
    link(p + "thumb_base", 0.02, (0.015, 0, 0), [("box", (0.03, 0.018, 0.018), (0.015, 0, 0), (0, 0, 0))],
         box_inertia(0.02, 0.03, 0.018, 0.018), "light")
    joint(p + "thumb_flex", p + "thumb_base", p + "thumb_link", (0.03, 0, 0), Y, rad(-90), rad(10), 0.6, 8, 0.002)
    link(p + "thumb_link", 0.02, (0.025, 0, 0), [("box", (0.05, 0.017, 0.017), (0.025, 0, 0), (0, 0, 0))],
         box_inertia(0.02, 0.05, 0.017, 0.017), "light")


def arm(side, s):
    p = side + "_"
    joint(p + "shoulder_pitch", "chest", p + "shoulder_pitch_link", (0, 0.2 * s, 0.28), Y, rad(-180), rad(60), 80, 6, 0.3)
    link(p + "shoulder_pitch_link", 1.2, (0, 0.03 * s, 0), [("sphere", (0.055,), (0, 0.03 * s, 0), (0, 0, 0))], small(1.2))
    joint(p + "shoulder_roll", p + "shoulder_pitch_link", p + "shoulder_roll_link", (0, 0.05 * s, 0), X,
          rad(-15 if s > 0 else -170), rad(170 if s > 0 else 15), 80, 6, 0.3)
    link(p + "shoulder_roll_link", 1.2, (0, 0, -0.03), [("cylinder", (0.045, 0.05), (0, 0, -0.025), (0, 0, 0))], small(1.2))
    joint(p + "shoulder_yaw", p + "shoulder_roll_link", p + "upper_arm", (0, 0, -0.05), Z, rad(-120), rad(120), 50, 6, 0.2)
    link(p + "upper_arm", 2.0, (0, 0, -0.12), [("cylinder", (0.045, 0.22), (0, 0, -0.13), (0, 0, 0))],
         cyl_inertia(2.0, 0.045, 0.24, 2), "grey")
    joint(p + "elbow", p + "upper_arm", p + "elbow_link", (0, 0, -0.26), Y, rad(-145), rad(0), 50, 6, 0.2)
    link(p + "elbow_link", 1.2, (0, 0, -0.04), [("cylinder", (0.04, 0.08), (0, 0, -0.04), (0, 0, 0))],
         cyl_inertia(1.2, 0.04, 0.08, 2), "grey")
    joint(p + "wrist_yaw", p + "elbow_link", p + "forearm", (0, 0, -0.08), Z, rad(-160), rad(160), 20, 8, 0.1)
    link(p + "forearm", 1.0, (0, 0, -0.08), [("cylinder", (0.035, 0.16), (0, 0, -0.08), (0, 0, 0))],
         cyl_inertia(1.0, 0.035, 0.16, 2), "grey")
    joint(p + "wrist_pitch", p + "forearm", p + "wrist_link", (0, 0, -0.17), Y, rad(-70), rad(70), 15, 8, 0.05)
    link(p + "wrist_link", 0.4, (0, 0, 0), [("sphere", (0.032,), (0, 0, 0), (0, 0, 0))], small(0.4, 0.025))
    joint(p + "wrist_roll", p + "wrist_link", p + "hand", (0, 0, 0), X, rad(-80), rad(80), 15, 8, 0.05)
    # The palm: 8 cm wide (x), 3 cm thick (y), 10 cm long (down -z).
    link(p + "hand", 0.5, (0, 0, -0.07), [("box", (0.085, 0.035, 0.1), (0, 0, -0.07), (0, 0, 0))],
         box_inertia(0.5, 0.085, 0.035, 0.1), "light")
    joint(p + "palm", p + "hand", p + "palm_frame", (0, -0.02 * s, -0.08), kind="fixed")
    link(p + "palm_frame", 0, None, [], None)
    hand(side, s, p + "hand")


def main():
    emit('<?xml version="1.0"?>')
    emit('<!-- Generated by generate_humanoid_urdf.py; edit that script, not this file. -->')
    emit('<robot name="humanoid">')
    for name, rgba in (("grey", "0.6 0.6 0.62 1"), ("dark", "0.25 0.25 0.28 1"), ("light", "0.85 0.85 0.85 1"),
                       ("black", "0.05 0.05 0.05 1")):
        emit('  <material name="%s"><color rgba="%s"/></material>' % (name, rgba))
    # Pelvis: floating base, origin 1.04 m above the soles when standing straight.
    link("pelvis", 8.0, (0, 0, 0), [("box", (0.18, 0.3, 0.14), (0, 0, 0), (0, 0, 0))],
         box_inertia(8.0, 0.18, 0.3, 0.14), "dark")
    leg("left", 1)
    leg("right", -1)
    joint("spine_yaw", "pelvis", "spine_yaw_link", (0, 0, 0.08), Z, rad(-30), rad(30), 150, 4, 1.0)
    link("spine_yaw_link", 1.0, (0, 0, 0), [("cylinder", (0.08, 0.07), (0, 0, 0.025), (0, 0, 0))], small(1.0), "dark")
    joint("spine_pitch", "spine_yaw_link", "spine_pitch_link", (0, 0, 0.05), Y, rad(-15), rad(45), 200, 4, 1.0)
    link("spine_pitch_link", 1.0, (0, 0, 0), [], small(1.0))
    joint("spine_roll", "spine_pitch_link", "chest", (0, 0, 0), X, rad(-20), rad(20), 200, 4, 1.0)
    link("chest", 14.0, (0, 0, 0.17), [("box", (0.22, 0.34, 0.32), (0, 0, 0.17), (0, 0, 0))],
         box_inertia(14.0, 0.22, 0.34, 0.32), "grey")
    arm("left", 1)
    arm("right", -1)
    joint("neck_yaw", "chest", "neck_link", (0, 0, 0.34), Z, rad(-80), rad(80), 10, 4, 0.05)
    link("neck_link", 0.3, (0, 0, 0.03), [("cylinder", (0.03, 0.06), (0, 0, 0.03), (0, 0, 0))],
         cyl_inertia(0.3, 0.03, 0.06, 2), "dark")
    joint("neck_pitch", "neck_link", "head", (0, 0, 0.05), Y, rad(-40), rad(60), 10, 4, 0.05)
    link("head", 2.5, (0.02, 0, 0.07), [("box", (0.18, 0.16, 0.18), (0.02, 0, 0.07), (0, 0, 0))],
         box_inertia(2.5, 0.18, 0.16, 0.18), "grey")
    # Stereo camera: center link (x forward), left/right eyes 50 mm apart, optical frames z forward.
    joint("head_camera", "head", "head_camera_link", (0.115, 0, 0.07), kind="fixed")
    link("head_camera_link", 0, None, [], None)
    for eye, y in (("left", 0.025), ("right", -0.025)):
        joint("head_camera_%s" % eye, "head_camera_link", "head_camera_%s_link" % eye, (0, y, 0), kind="fixed")
        link("head_camera_%s_link" % eye, 0, None, [], None)
        joint("head_camera_%s_optical" % eye, "head_camera_%s_link" % eye, "head_camera_%s_optical_frame" % eye,
              (0, 0, 0), kind="fixed", rpy=(-math.pi / 2, 0, -math.pi / 2))
        link("head_camera_%s_optical_frame" % eye, 0, None, [], None)
    emit('</robot>')
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
