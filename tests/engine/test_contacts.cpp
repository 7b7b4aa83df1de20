// Contacts become events: drop test timing, rotor strikes, phases and stopping.

#include <gtest/gtest.h>

#include <cmath>

#include "engine_test_util.hpp"

namespace quadsim {
namespace {

const ContactEvent* first_begin(const std::vector<ContactEvent>& history) {
  for (const ContactEvent& e : history) {
    if (e.phase == ContactPhase::begin) return &e;
  }
  return nullptr;
}

Obstacle box_named(const std::string& name, const Eigen::Vector3d& half_m, const Eigen::Vector3d& p_W) {
  Obstacle o;
  o.name = name;
  o.shape = BoxShape{half_m};
  o.p_W_m = p_W;
  return o;
}

TEST(Contacts, DropOntoANamedBoxFirstTouchesAtTheFreeFallTime) {
  SimConfig c;
  test::vehicle(c).airframe.linear_drag_kg_s.setZero();  // the closed form sqrt(2 d / g) is drag-free
  const double top_m = 0.5;
  c.world.obstacles.push_back(box_named("landing_pad", {0.6, 0.6, 0.25}, {0.0, 0.0, top_m - 0.25}));
  const double gap_m = 0.3;
  test::vehicle(c).initial.state.p_W = {0.0, 0.0, top_m + test::rest_height_m(c) + gap_m};
  const auto r = test::run_for(c, test::motors_off(), 0.5);

  const ContactEvent* e = first_begin(r.contacts);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->other, "landing_pad");
  EXPECT_EQ(e->part.rfind("leg_", 0), 0u) << e->part;
  const double t_expected_s = std::sqrt(2.0 * gap_m / test::gravity_m_s2(c));
  EXPECT_NEAR(e->t_s, t_expected_s, 2e-3);
  EXPECT_GT(e->normal_impulse_N_s, 0.0);
  EXPECT_NEAR(e->n_W.z(), 1.0, 1e-6);
  EXPECT_NEAR(e->p_W_m.z(), top_m, 2e-3);
  // Impact speed g t, within a tick of free fall.
  EXPECT_NEAR(e->relative_speed_m_s, test::gravity_m_s2(c) * t_expected_s, 0.02);
  std::printf("first contact at %.4f s (closed form %.4f s), part %s, impulse %.4f N s, speed %.3f m/s\n", e->t_s,
              t_expected_s, e->part.c_str(), e->normal_impulse_N_s, e->relative_speed_m_s);
}

// Flies sideways (+y) at 1 m/s past a thin vertical pole at x = pole_x_m.
test::Run fly_past_pole(double pole_x_m) {
  SimConfig c;
  test::vehicle(c).airframe.linear_drag_kg_s.setZero();
  test::vehicle(c).initial.state.p_W = {0.0, 0.0, 1.0};
  test::vehicle(c).initial.state.v_W = {0.0, 1.0, 0.0};
  Obstacle pole;
  pole.name = "pole";
  pole.shape = CylinderShape{.radius_m = 0.002, .half_height_m = 1.0};
  pole.p_W_m = {pole_x_m, 0.5, 1.0};
  c.world.obstacles.push_back(pole);
  InputSource input = test::hover_input(c);
  return test::run_for(c, input, 1.0);
}

TEST(Contacts, RotorStrikeOnAThinPoleIsAContactAndFiveCmFurtherOutIsNot) {
  const MeshAsset mesh = load_mesh(VehicleDesc{}.mesh_file);
  const MeshPart* rotor = find_part(mesh, "rotor_1");
  const MeshPart* hub = find_part(mesh, "hub");
  ASSERT_TRUE(rotor && hub);
  double rotor_max_x = 0.0, hub_max_x = 0.0, others_max_x = 0.0;
  for (const MeshPart& part : mesh.parts) {
    for (const Eigen::Vector3f& p : part.positions_m) {
      if (&part == rotor)
        rotor_max_x = std::max(rotor_max_x, double(p.x()));
      else if (&part == hub)
        hub_max_x = std::max(hub_max_x, double(p.x()));
      else
        others_max_x = std::max(others_max_x, double(p.x()));
    }
  }
  // 4.5 cm inside the disc's rim: through rotor 1 only, well clear of the hub.
  const double pole_x_m = rotor_max_x - 0.045;
  ASSERT_GT(pole_x_m - 0.002, others_max_x + 0.01);
  ASSERT_GT(pole_x_m, hub_max_x + 0.2);

  const test::Run hit = fly_past_pole(pole_x_m);
  const ContactEvent* e = first_begin(hit.contacts);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->other, "pole");
  EXPECT_EQ(e->part, "rotor_1");
  EXPECT_NEAR(e->p_W_m.x(), pole_x_m, 0.003);

  const test::Run miss = fly_past_pole(pole_x_m + 0.05);
  EXPECT_TRUE(miss.contacts.empty());
  EXPECT_GT(miss.data.state[0].p_W.y(), 0.9) << "it flew past the pole";
}

TEST(Contacts, BeginPersistAndEndAreToldApart) {
  SimConfig c;
  c.world.ground.material.restitution = 0.0;
  test::vehicle(c).initial.state.p_W = {0.0, 0.0, test::rest_height_m(c) + 0.02};
  // Motors off until it has landed, then full throttle lifts it off again.
  const RotorVector off = RotorVector::Zero(),
                    full = RotorVector::Constant(test::vehicle(c).airframe.motor.w_max_rad_s);
  InputSource input = RotorSpeedTable({{0.0, off}, {0.3, off}, {0.301, full}});
  SimModel model = make_model(c);
  SimData d(model);
  test::ContactHistory history;
  attach(model, d, history);
  int begins = 0, persists = 0, ends = 0;
  while (d.t_s < 0.8) {
    step(model, d, std::span(&input, 1));
    for (const ContactEvent& e : d.contacts) {
      EXPECT_EQ(e.other, "ground");
      EXPECT_EQ(e.other_id, 0);
      EXPECT_EQ(e.vehicle, 0);
      begins += e.phase == ContactPhase::begin;
      persists += e.phase == ContactPhase::persist;
      ends += e.phase == ContactPhase::end;
    }
  }
  EXPECT_EQ(begins, 1);
  EXPECT_GT(persists, 100);
  EXPECT_EQ(ends, 1);
  ASSERT_EQ(history.events.size(), 2u);
  EXPECT_EQ(history.events[0].phase, ContactPhase::begin);
  EXPECT_EQ(history.events[1].phase, ContactPhase::end);
  EXPECT_GT(history.events[1].t_s, 0.3);
}

TEST(Contacts, ScenarioCanStopAtTheFirstCollision) {
  SimConfig c;
  c.stop_on_first_contact = true;
  test::vehicle(c).airframe.linear_drag_kg_s.setZero();
  test::vehicle(c).initial.state.p_W = {0.0, 0.0, test::rest_height_m(c) + 0.2};
  const auto r = test::run_for(c, test::motors_off(), 5.0);
  EXPECT_EQ(r.data.status.reason, StopReason::contact);
  EXPECT_NEAR(r.data.status.t_s, std::sqrt(2.0 * 0.2 / 9.81), 2e-3);
  EXPECT_NE(r.data.status.detail.find("ground"), std::string::npos) << r.data.status.detail;
}

}  // namespace
}  // namespace quadsim
