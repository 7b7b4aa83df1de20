#pragma once
// Contacts between a vehicle and the rest of the world, as events. A pair of vehicles is
// one event, reported by the vehicle listed first (the lower index).

#include <Eigen/Core>
#include <string>

#include "quadsim/fields/fields.hpp"

namespace quadsim {

enum class ContactPhase {
  begin,    // first tick the pair touches
  persist,  // touched last tick and still touches
  end,      // touched last tick, no longer touches (point, normal, impulse are last tick's)
};
template <>
struct EnumNames<ContactPhase> {
  static constexpr std::array<std::string_view, 3> names{"begin", "persist", "end"};
};

// One vehicle/other-body pair in one tick. Several manifold points (one manifold per
// vehicle part) are summed: the impulse is their total, and the point, normal, part and
// speed are those of the point that carried the largest impulse (the deepest if none).
struct ContactEvent {
  double t_s = 0.0;  // end of the tick [s]
  ContactPhase phase = ContactPhase::begin;
  int vehicle = 0;                                  // index into SimConfig::vehicles
  int other_id = 0;                                 // body id of the other body (SimModel::body_name)
  std::string other;                                // its name: an obstacle's, "ground", or a vehicle's
  int other_vehicle = -1;                           // the other body's vehicle index; -1 if not a vehicle
  std::string part;                                 // the vehicle mesh part, e.g. "rotor_1"
  std::string other_part;                           // the other vehicle's mesh part; empty if not a vehicle
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();  // contact point on the other body [m]
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();    // unit normal from the other body toward the vehicle
  double normal_impulse_N_s = 0.0;                  // total normal impulse over the tick [N s]
  // |velocity of the vehicle's point - the other body's| at the start of the tick (the
  // ground and obstacles are static) [m/s]
  double relative_speed_m_s = 0.0;
};

}  // namespace quadsim
