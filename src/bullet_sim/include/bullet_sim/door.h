// An articulated door: a fixed frame (posts, header, door stops, wall), a panel on a vertical
// hinge with a spring closer, a lever handle on its own spring-returned joint, and a latch that
// holds the panel closed until the lever is turned past its release angle.
//
// Door frame convention: origin on the floor at the middle of the doorway, in the wall's middle
// plane; +x points away from the approach side, so a robot walks along +x through it. "Right"
// and "left" name the hinge side as seen by the approaching robot; a pull door opens toward -x
// (toward the robot), a push door toward +x, and its panel sits recessed at the far face.
#pragma once

#include "bullet_sim/shapes.h"
#include "bullet_sim/world_description.h"

#include <Eigen/Geometry>
#include <memory>
#include <vector>

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;
class btMultiBodyJointLimitConstraint;
class btMultiBodyConstraint;
class btCollisionShape;

namespace bullet_sim {
enum class DoorHandle {
  Lever,   // turned down about the panel normal, on both faces
  Knob,    // turned about the panel normal, on both faces
  PushBar  // pressed toward the panel, approach face of push doors only
};

struct DoorParameters {
  DoorHandle handle = DoorHandle::Lever;
  double width = 0.91;        // clear opening between the posts, m
  double height = 2.03;       // opening height, m
  double thickness = 0.045;   // panel, m
  double frame_depth = 0.14;  // posts, along x, m
  double post_width = 0.08;   // m
  double wall_width = 1.2;    // wall on each side of the frame, m (0 = none)
  double panel_mass = 20.0;   // kg
  bool hinge_right = true;
  bool push = false;
  double max_open = 1.75;         // rad, the door stop at full swing
  double closer_stiffness = 6.0;  // N m / rad
  double closer_preload = 3.0;    // N m at the closed position
  double closer_damping = 8.0;    // N m s / rad
  double hinge_friction = 0.5;    // N m, Coulomb
  double lever_height = 1.0;      // m above the floor
  double lever_length = 0.13;     // m
  double lever_stiffness = 0.6;   // N m / rad
  double lever_preload = 0.3;     // N m at rest
  double lever_damping = 0.03;    // N m s / rad
  double lever_max = 1.05;        // rad, the lever's end stop
  double lever_release = 0.61;    // rad; below this the latch holds a closed panel
  double latch_engage = 0.02;     // rad of panel opening inside which the latch catches

  // Reads the world-file keys (see README: width, closer.stiffness, lever.release_deg, ...).
  // Throws std::runtime_error for an unknown handle or a push bar on a pull door.
  static DoorParameters fromDescription(const ObjectDescription& object);
  // The detector class of the handle: door_lever, door_knob or push_bar.
  const char* handleClass() const;
};

class Door {
 public:
  // instance ids: panel, lever, frame (frame and wall share `frame_instance`).
  Door(btMultiBodyDynamicsWorld* world, const DoorParameters& params, const Eigen::Isometry3d& pose, double dt,
       int panel_instance, int lever_instance, int frame_instance);
  ~Door();
  Door(const Door&) = delete;
  Door& operator=(const Door&) = delete;

  // Closer and lever springs and the latch; call before every physics step.
  void update();

  double hingeAngle() const;  // rad, 0 closed, positive open
  double hingeVelocity() const;
  double leverAngle() const;  // rad, 0 at rest, positive turned down
  bool latched() const { return latched_; }
  const Eigen::Isometry3d& pose() const { return pose_; }
  const DoorParameters& parameters() const { return params_; }

  // Part poses: 0 = panel, 1 = lever (URDF-like link frames at their joint axes).
  Eigen::Isometry3d partPose(int part) const;
  // Force at a world point on the panel (part 0) or lever (part 1).
  void applyForce(int part, const Eigen::Vector3d& force, const Eigen::Vector3d& point);
  void applyTorque(int part, const Eigen::Vector3d& torque);  // world frame
  // Puts the panel and lever at the given angles, at rest.
  void setAngles(double hinge, double lever);

  void collectRenderItems(std::vector<RenderItem>& out) const;
  btMultiBody* multiBody() const { return body_; }
  Eigen::Isometry3d comPose(int link) const;  // Bullet's link frame (at the COM); -1 = frame

 private:
  void addPart(int link, const Shape& shape, const Eigen::Isometry3d& local_in_link, const Color& color, int instance,
               bool collide);

  btMultiBodyDynamicsWorld* world_;
  DoorParameters params_;
  Eigen::Isometry3d pose_;
  btMultiBody* body_ = nullptr;
  btMultiBodyJointLimitConstraint* latch_ = nullptr;
  std::vector<btMultiBodyConstraint*> constraints_;
  std::vector<btMultiBodyLinkCollider*> colliders_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::pair<int, VisualPart>> visuals_;  // relative to the link's COM frame
  Eigen::Vector3d panel_com_, lever_com_;            // in their own link frames, from the pivot
  bool latched_ = true;
};
}  // namespace bullet_sim
