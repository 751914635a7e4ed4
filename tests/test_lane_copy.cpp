// The AVX-512 and AVX2 lane copies and contact tests against their portable definitions: the same values
// in the same lanes, the same pairs noted in the same order, for every count and at the
// boundaries (a last record at the array's end, spheres exactly touching, a NaN position).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "creepdem/platform/avx2_records.hpp"
#include "creepdem/platform/avx512_records.hpp"
#include "creepdem/contact/lane_copy.hpp"
#include "creepdem/contact/pair_notes.hpp"

namespace creepdem {
namespace {

std::vector<double> random_records(std::size_t doubles, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> records(doubles);
  for (double& v : records) v = value(random);
  return records;
}

using LaneCopy = void (*)(const double*, std::size_t, const std::uint32_t*, int, int, double* const[4]);

// Copies `count` records (stride, fields) picked at random, the array's last record among them.
void expect_same_copies(LaneCopy copy, std::size_t stride, int fields, int count) {
  const std::size_t records = 50;
  const std::vector<double> data = random_records(records * stride, 3);
  std::mt19937 random(static_cast<unsigned>(count));
  std::vector<std::uint32_t> index(static_cast<std::size_t>(count));
  for (auto& i : index) i = static_cast<std::uint32_t>(random() % records);
  if (count > 0) index.back() = records - 1;
  std::vector<double> portable(4 * 64, -7.0), vector(4 * 64, -7.0);
  double* const to_portable[4] = {&portable[0], &portable[64], &portable[128], &portable[192]};
  double* const to_vector[4] = {&vector[0], &vector[64], &vector[128], &vector[192]};
  copy_records_into_lanes_portable(data.data(), stride, index.data(), count, fields, to_portable);
  copy(data.data(), stride, index.data(), count, fields, to_vector);
  EXPECT_EQ(portable, vector) << "stride " << stride << ", fields " << fields << ", count " << count;
  for (int c = 0; c < count; ++c)  // the definition itself
    ASSERT_EQ(portable[64 * (fields - 1) + static_cast<std::size_t>(c)],
              data[stride * index[static_cast<std::size_t>(c)] + static_cast<std::size_t>(fields - 1)]);
}

TEST(LaneCopy, Avx512CopyGivesThePortableLanes) {
  if (!avx512_available()) GTEST_SKIP() << "this CPU has no AVX-512";
  for (int count = 0; count <= 64; ++count) {
    expect_same_copies(copy_records_into_lanes_avx512, 3, 3, count);  // a Vec3 array
    expect_same_copies(copy_records_into_lanes_avx512, 6, 4, count);  // ContactState: shear force and slip
  }
}

TEST(LaneCopy, Avx2CopyGivesThePortableLanes) {
  if (!avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  for (int count = 0; count <= 64; ++count) {
    expect_same_copies(copy_records_into_lanes_avx2, 3, 3, count);
    expect_same_copies(copy_records_into_lanes_avx2, 6, 4, count);
  }
}

// The one-pair test, as the pair loop's portable path does it, to the nearest image in `cell`.
Vec3 branch_of(const std::vector<Vec3>& position, std::uint32_t i, std::uint32_t j, const PeriodicCell& cell) {
  return cell.nearest(position[j] - position[i]);
}
bool in_contact(const std::vector<Vec3>& position, const std::vector<double>& radius, std::uint32_t i,
                std::uint32_t j, const PeriodicCell& cell) {
  const double touch = radius[i] + radius[j];
  return !(norm_squared(branch_of(position, i, j, cell)) >= touch * touch);
}

// A vector test of `width` pairs against the one-pair test: the same pairs in the same lists in
// the same order, with the same branches (as bits) and radii, in a box without periodicity
// and in periodic cells straight and tilted (pairs across the faces among them).
void expect_notes_of_one_pair_test(PairTest test, std::uint32_t width) {
  const std::size_t spheres = 40, pairs = 203;  // not a multiple of 8: a tail is left
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(0.0, 3.0), size(0.3, 0.6);
  std::vector<Vec3> position(spheres);
  std::vector<double> radius(spheres);
  for (std::size_t s = 0; s < spheres; ++s) {
    position[s] = {coordinate(random), coordinate(random), coordinate(random)};
    radius[s] = size(random);
  }
  // Spheres 0 and 1 exactly touching (|branch|^2 == touch^2: apart), 2 at a NaN (in contact).
  position[0] = {0, 0, 0}, position[1] = {1.0, 0, 0}, radius[0] = radius[1] = 0.5;
  position[2].y = std::nan("");
  std::vector<std::uint32_t> first(pairs), partner(pairs);
  for (std::size_t k = 0; k < pairs; ++k) {
    first[k] = static_cast<std::uint32_t>(k * spheres / pairs);
    partner[k] = static_cast<std::uint32_t>(random() % spheres);
  }
  first[0] = 0, partner[0] = 1, first[1] = 1, partner[1] = 2, partner[pairs - 1] = spheres - 1;
  const Box box{{0.0, 0.0, 0.0}, {3.0, 3.0, 3.0}};
  const PeriodicCell walls{}, straight = PeriodicCell::of(box, {}, {}), tilted = PeriodicCell::of(box, {}, {}, 0.7);
  ASSERT_FALSE(in_contact(position, radius, 0, 1, walls));
  ASSERT_TRUE(in_contact(position, radius, 1, 2, walls));

  // Lists that fill up (16) or not (64) before the end; every partner the block's own (40), or
  // those from 25 on cross pairs, which neither list takes.
  int across = 0;  // pairs in contact through a face
  for (const PeriodicCell* cell : {&walls, &straight, &tilted})
    for (const auto& [full, partner_end] :
         {std::pair{64, 40u}, std::pair{16, 40u}, std::pair{64, 25u}, std::pair{16, 25u}}) {
      const auto lanes = std::make_unique<PairLanes>();
      std::vector<std::uint32_t> separated(PairLanes::size + PairLanes::overflow);
      std::vector<std::uint32_t> expected_contacts, expected_separated, contacts, separations;
      PairNotes notes{*lanes, 0, separated.data(), 0};
      std::uint32_t k = 0, own_pairs = 0;
      while (k + width <= pairs) {
        const std::uint32_t next = test(position.data(), radius.data(), first.data(), partner.data(), k, pairs,
                                        partner_end, full, notes, nullptr, *cell);
        ASSERT_GT(next, k);
        ASSERT_EQ((next - k) % width, 0u);
        for (; k < next; ++k) {
          if (partner[k] >= partner_end) continue;
          ++own_pairs;
          (in_contact(position, radius, first[k], partner[k], *cell) ? expected_contacts : expected_separated)
              .push_back(k);
        }
        ASSERT_TRUE(next + width > pairs || notes.contacts >= full || notes.separations >= full);  // why it stopped
        for (int c = 0; c < notes.contacts; ++c) {
          const std::uint32_t pair = lanes->pair[c], i = first[pair], j = partner[pair];
          EXPECT_EQ(lanes->first[c], i);
          EXPECT_EQ(lanes->second[c], j);
          const Vec3 branch = branch_of(position, i, j, *cell);  // NaN for sphere 2: compared as bits
          EXPECT_EQ(std::memcmp(&lanes->branch_x[c], &branch.x, sizeof(double)), 0);
          EXPECT_EQ(std::memcmp(&lanes->branch_y[c], &branch.y, sizeof(double)), 0);
          EXPECT_EQ(std::memcmp(&lanes->branch_z[c], &branch.z, sizeof(double)), 0);
          EXPECT_EQ(lanes->radius_first[c], radius[i]);
          EXPECT_EQ(lanes->radius_second[c], radius[j]);
          const Vec3 direct = position[j] - position[i];
          across += !(branch.x == direct.x && branch.y == direct.y && branch.z == direct.z);
          contacts.push_back(pair);
        }
        separations.insert(separations.end(), separated.begin(), separated.begin() + notes.separations);
        notes.contacts = notes.separations = 0;  // as the pair loop does once it has used them
      }
      EXPECT_EQ(k, pairs / width * width);
      EXPECT_EQ(contacts, expected_contacts);
      EXPECT_EQ(separations, expected_separated);
      EXPECT_EQ(contacts.size() + separations.size(), own_pairs);
      if (partner_end < spheres) {
        EXPECT_LT(own_pairs, k);  // some were left out
      }
    }
  EXPECT_GT(across, 0);  // the periodic cells were tested through their faces
}

TEST(PairTest, ByEightNotesThePairsOfTheOnePairTest) {
  if (!avx512_available()) GTEST_SKIP() << "this CPU has no AVX-512";
  expect_notes_of_one_pair_test(note_pairs_by_eight_avx512, 8);
}

TEST(PairTest, ByFourNotesThePairsOfTheOnePairTest) {
  if (!avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  expect_notes_of_one_pair_test(note_pairs_by_four_avx2, 4);
}

}  // namespace
}  // namespace creepdem
