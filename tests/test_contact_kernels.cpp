// The pair loop's lanes against the one-contact kernels they are built from: on random contacts,
// for every normal, tangential and friction law and with rolling resistance, the lanes give the same bits as the kernels applied contact by
// contact (geometry, contact-point velocity, elastic trial, friction, loads), as the walls and
// outputs apply them.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include "creepdem/contact/contact_point.hpp"
#include "creepdem/contact/pair_lanes.hpp"
#include "creepdem/geometry/sphere_pair.hpp"
#include "creepdem/laws/registry.hpp"

namespace creepdem {
namespace {

struct RandomContact {
  Vec3 branch, first_velocity, second_velocity, first_spin, second_spin;
  double first_radius, second_radius;
  ContactState state;
  Vec3 rolling_moment;  // N m, on the first sphere
};

// Contacts of the Table 1 sample's kind: radii 0.75-1 mm, overlaps up to 1e-5 m, speeds of
// shearing and of the dynamics, shear histories from none to past the friction limit (of the
// normal force `normal_force_of(overlap, R*)`), with and without slip so far (paper mode's two
// branches).
template <typename NormalForceOf>
std::vector<RandomContact> random_contacts(int count, std::uint64_t seed, NormalForceOf normal_force_of) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  const auto vector_of = [&](double scale) { return Vec3{unit(random), unit(random), unit(random)} * scale; };
  std::vector<RandomContact> contacts;
  for (int c = 0; c < count; ++c) {
    RandomContact k;
    k.first_radius = 7.5e-4 + 2.5e-4 * fraction(random);
    k.second_radius = 7.5e-4 + 2.5e-4 * fraction(random);
    Vec3 direction = vector_of(1.0);
    direction = direction * (1.0 / norm(direction));
    const double overlap = 1e-5 * fraction(random);
    k.branch = direction * (k.first_radius + k.second_radius - overlap);
    k.first_velocity = vector_of(1e-3);
    k.second_velocity = vector_of(1e-3);
    k.first_spin = vector_of(1.0);
    k.second_spin = vector_of(1.0);
    const double normal_force = normal_force_of(overlap, reduced_radius_of(k.first_radius, k.second_radius));
    const bool unloaded = c % 7 == 0;
    k.state.shear_force = unloaded ? Vec3{} : vector_of(1.2 * normal_force);
    k.state.accumulated_slip = c % 3 == 0 ? 0.0 : 1e-6 * fraction(random);
    k.state.sliding_speed = 0.0;
    k.state.friction_memory = 1e-3 * fraction(random);
    // Rolling moments from none to past a limit of mu_r = 0.1 (0.1 R* Fn).
    k.rolling_moment = c % 5 == 0 ? Vec3{} : vector_of(0.12 * reduced_radius_of(k.first_radius, k.second_radius) * normal_force);
    contacts.push_back(k);
  }
  return contacts;
}

struct Loads {
  Vec3 trial;  // N, the elastic trial before friction
  ContactState state;
  Vec3 force, moment;
  double normal_force;
  double stiffness = 0;  // N/m, the tangential spring's
  Vec3 rolling_moment;   // N m
};

// One contact by the kernels, as the walls do it.
template <typename Springs, typename FrictionLaw, typename Rolling>
Loads one_by_one(const RandomContact& k, const Springs& springs, const FrictionLaw& law, const Rolling& rolling,
                 double time_step) {
  const SpherePair pair = sphere_pair_of_branch(k.branch, k.first_radius, k.second_radius);
  const ContactLevers levers = contact_levers(k.first_radius, k.second_radius, pair.overlap);
  const Vec3 relative = relative_contact_velocity(k.first_velocity, k.first_spin, levers.first, k.second_velocity,
                                                  k.second_spin, levers.second, pair.unit_normal);
  const Vec3 tangential = tangential_part(relative, pair.unit_normal);
  const double reduced_radius = reduced_radius_of(k.first_radius, k.second_radius);
  const double stiffness = laws::tangential_stiffness(springs.tangential, pair.overlap, reduced_radius);
  Loads out{{}, k.state, {}, {}, laws::normal_force(springs.normal, pair.overlap, reduced_radius), 0.0, {}};
  out.trial = laws::elastic_trial_force(laws::rotated_into_tangent_plane(k.state.shear_force, pair.unit_normal),
                                        tangential, time_step, stiffness);
  out.state.shear_force = out.trial;
  out.stiffness = stiffness;
  laws::apply_friction(law, out.state, {out.normal_force, stiffness, time_step, norm(tangential)});
  out.force = contact_force(pair.unit_normal, out.normal_force, out.state.shear_force);
  out.moment = cross(pair.unit_normal, out.state.shear_force);
  if constexpr (Rolling::active)
    out.rolling_moment = laws::rolling_moment(
        rolling, k.rolling_moment, pair.unit_normal, k.first_spin - k.second_spin,
        {out.normal_force, laws::normal_stiffness(springs.normal, pair.overlap, reduced_radius), stiffness,
         pair.overlap, reduced_radius, time_step});
  return out;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// mu_r of a rolling law (with or without twisting).
double rolling_coefficient(const laws::ElasticPlasticRolling& law) { return law.coefficient; }
double rolling_coefficient(const laws::ElasticPlasticTwisting& law) { return law.rolling.coefficient; }

template <typename Springs, typename FrictionLaw, typename Rolling>
void expect_lanes_match_kernels(const Springs& springs, const FrictionLaw& law, const Rolling& rolling,
                                std::uint64_t seed) {
  constexpr double time_step = 4.33e-7;
  const std::vector<RandomContact> contacts = random_contacts(
      PairLanes::size, seed, [&](double overlap, double r) { return laws::normal_force(springs.normal, overlap, r); });
  std::vector<ContactState> states;
  std::vector<Vec3> first_velocity, first_spin, second_velocity, second_spin, rolling_moments;
  PairLanes lanes;
  clear_overflow(lanes);
  for (int c = 0; c < PairLanes::size; ++c) {
    const RandomContact& k = contacts[static_cast<std::size_t>(c)];
    states.push_back(k.state);
    first_velocity.push_back(k.first_velocity);
    first_spin.push_back(k.first_spin);
    second_velocity.push_back(k.second_velocity);
    second_spin.push_back(k.second_spin);
    rolling_moments.push_back(k.rolling_moment);
    lanes.pair[c] = lanes.first[c] = lanes.second[c] = static_cast<std::uint32_t>(c);
    lanes.branch_x[c] = k.branch.x;
    lanes.branch_y[c] = k.branch.y;
    lanes.branch_z[c] = k.branch.z;
    lanes.radius_first[c] = k.first_radius;
    lanes.radius_second[c] = k.second_radius;
  }
  lanes.friction.count = PairLanes::size;
  copy_into_lanes(lanes, first_velocity.data(), first_spin.data(), second_velocity.data(), second_spin.data(),
                  states.data());
  if constexpr (Rolling::active) copy_rolling_into_lanes(lanes, rolling_moments.data());
  contact_kinematics(lanes, states.data(), springs, time_step, true, rolling);
  laws::apply_friction_lanes(law, lanes.friction, time_step);
  contact_loads(lanes);

  int sliding = 0, newton = 0, rolling_capped = 0;
  for (int c = 0; c < PairLanes::size; ++c) {
    const RandomContact& contact = contacts[static_cast<std::size_t>(c)];
    const Loads one = one_by_one(contact, springs, law, rolling, time_step);
    const ContactState lane = lanes.friction.state(c);
    SCOPED_TRACE(testing::Message() << "contact " << c);
    EXPECT_TRUE(same_bits(lanes.friction.normal_force[c], one.normal_force));
    EXPECT_TRUE(same_bits(lanes.friction.tangential_stiffness[c], one.stiffness));
    EXPECT_TRUE(same_bits(lane.shear_force.x, one.state.shear_force.x));
    EXPECT_TRUE(same_bits(lane.shear_force.y, one.state.shear_force.y));
    EXPECT_TRUE(same_bits(lane.shear_force.z, one.state.shear_force.z));
    EXPECT_TRUE(same_bits(lane.accumulated_slip, one.state.accumulated_slip));
    EXPECT_TRUE(same_bits(lane.sliding_speed, one.state.sliding_speed));
    EXPECT_TRUE(same_bits(lane.friction_memory, one.state.friction_memory));
    EXPECT_TRUE(same_bits(lanes.force_x[c], one.force.x));
    EXPECT_TRUE(same_bits(lanes.force_y[c], one.force.y));
    EXPECT_TRUE(same_bits(lanes.force_z[c], one.force.z));
    EXPECT_TRUE(same_bits(lanes.moment_x[c], one.moment.x));
    EXPECT_TRUE(same_bits(lanes.moment_y[c], one.moment.y));
    EXPECT_TRUE(same_bits(lanes.moment_z[c], one.moment.z));
    if constexpr (Rolling::active) {
      EXPECT_TRUE(same_bits(lanes.rolling.x[c], one.rolling_moment.x));
      EXPECT_TRUE(same_bits(lanes.rolling.y[c], one.rolling_moment.y));
      EXPECT_TRUE(same_bits(lanes.rolling.z[c], one.rolling_moment.z));
      const double limit = rolling_coefficient(rolling) * reduced_radius_of(contact.first_radius, contact.second_radius) *
                           one.normal_force;
      rolling_capped += norm(one.rolling_moment) >= limit * (1.0 - 1e-12) ? 1 : 0;
    }
    sliding += one.state.sliding_speed > 0.0 ? 1 : 0;
    if constexpr (std::is_same_v<FrictionLaw, laws::EyringSlider>) {
      const double spring = one.stiffness * law.rate.rate_prefactor * time_step;
      newton += laws::slow_creep_step(norm(one.trial), one.normal_force, spring, law.rate).solved ? 0 : 1;
    }
  }
  // Both sides of a cap's branch were met: some contacts slid, some did not (under the slider
  // every loaded contact creeps); some rolled at the limit, some below it.
  EXPECT_GT(sliding, 0);
  if constexpr (Rolling::active) {
    EXPECT_TRUE(rolling_capped > 0 && rolling_capped < PairLanes::size) << rolling_capped;
  }
  if constexpr (std::is_same_v<FrictionLaw, laws::EyringSlider>) {
    // The slider's contacts met both of its solutions: the one-step one and Newton's.
    EXPECT_TRUE(newton > 0 && newton < PairLanes::size) << newton;
  } else if constexpr (!std::is_same_v<FrictionLaw, laws::RateAndState> &&
                       !std::is_same_v<FrictionLaw, laws::RateAndStateSlip>) {  // which creep wherever loaded
    EXPECT_LT(sliding, PairLanes::size);
  }
}

laws::ContactModel table1_model() {
  laws::ContactModel model;
  laws::set_rate_inputs(model.friction_values, {293.0, 2.8e-10, 1e9, 105e3});
  model.friction_values.set("contact.initial_friction_coefficient", 0.5);
  return model;
}

// The check above for one friction law under every pair of normal and tangential laws.
template <typename FrictionLaw, typename Rolling = laws::NoRolling>
void expect_lanes_match_kernels_for_all_springs(laws::ContactModel model, const FrictionLaw& law,
                                                const Rolling& rolling = {}) {
  for (int normal = 0; normal < static_cast<int>(laws::NormalLaws::size); ++normal)
    for (int tangential = 0; tangential < static_cast<int>(laws::TangentialLaws::size); ++tangential) {
      model.normal = normal;
      model.tangential = tangential;
      SCOPED_TRACE(testing::Message() << laws::NormalLaws::names[static_cast<std::size_t>(normal)] << " + "
                                      << laws::TangentialLaws::names[static_cast<std::size_t>(tangential)]);
      laws::with_springs(model, [&](const auto& springs) {
        for (std::uint64_t seed : {1, 2, 3}) expect_lanes_match_kernels(springs, law, rolling, seed);
      });
    }
}

TEST(ContactKernels, LanesGiveTheOneContactBitsWithCoulomb) {
  expect_lanes_match_kernels_for_all_springs(table1_model(), laws::Coulomb{0.5});
}

TEST(ContactKernels, LanesGiveTheOneContactBitsWithTheEyringSlider) {
  const laws::ContactModel model = table1_model();
  expect_lanes_match_kernels_for_all_springs(model, laws::EyringSlider::from(model.friction_values, 1.0));
}

TEST(ContactKernels, LanesGiveTheOneContactBitsInPaperMode) {
  const laws::ContactModel model = table1_model();
  expect_lanes_match_kernels_for_all_springs(model, laws::RateProcessPaper::from(model.friction_values, 1.0));
}

TEST(ContactKernels, LanesGiveTheOneContactBitsWithRateAndState) {
  const laws::ContactModel model = table1_model();
  expect_lanes_match_kernels_for_all_springs(model, laws::RateAndState::from(model.friction_values, 1.0));
  expect_lanes_match_kernels_for_all_springs(model, laws::RateAndStateSlip::from(model.friction_values, 1.0));
}

TEST(ContactKernels, LanesGiveTheOneContactBitsWithRollingResistance) {
  const laws::ContactModel model = table1_model();
  const laws::ElasticPlasticRolling rolling{0.1, 2.25};
  expect_lanes_match_kernels_for_all_springs(model, laws::Coulomb{0.5}, rolling);
  expect_lanes_match_kernels_for_all_springs(model, laws::EyringSlider::from(model.friction_values, 1.0), rolling);
}

TEST(ContactKernels, LanesGiveTheOneContactBitsWithTwistingResistance) {
  const laws::ContactModel model = table1_model();
  const laws::ElasticPlasticTwisting twisting{{0.1, 2.25}, 0.5};
  expect_lanes_match_kernels_for_all_springs(model, laws::Coulomb{0.5}, twisting);
  expect_lanes_match_kernels_for_all_springs(model, laws::EyringSlider::from(model.friction_values, 1.0), twisting);
}

}  // namespace
}  // namespace creepdem
