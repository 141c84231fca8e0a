// The verdict's rules (src/fly/flight_verdict.h) on drone summaries made by hand, without a
// flight: which failure codes a drone gets and the sentence each rule says.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fly/flight_verdict.h"

namespace swarmsim {
namespace {

// A drone that arrived and broke no rule (clearances as a flight without obstacles leaves them).
DroneSummary clean_drone() {
  DroneSummary s;
  s.reached_goal = true;
  s.min_clearance = s.min_separation = s.min_ground_clearance = kInfinity;
  return s;
}

TEST(VerdictRulesTest, CleanArrivalHasNoReasonAndNoCode) {
  DroneSummary s = clean_drone();
  std::vector<std::string> why;
  verdict_reasons(FlightSettings{}, VerdictLimits{}, 0.4, 30, 0, s, why);
  EXPECT_TRUE(why.empty());
  EXPECT_TRUE(s.failures.empty());
}

TEST(VerdictRulesTest, EveryRuleGivesItsCodeInOrderAndNamesDronesAndObstaclesFromOne) {
  FlightSettings fs;
  fs.corridor = 5;
  fs.tilt_limit_deg = 70;
  fs.goal_tolerance = 5;
  DroneSummary s;
  s.contacts.drone_obstacle = 2, s.first_contact_obstacle = 2, s.first_obstacle_contact = 9.871;
  s.contacts.drone_ground = 1, s.first_ground_contact = 6.61;
  s.contacts.drone_drone = 1, s.first_contact_drone = 4, s.first_drone_contact = 8.53;
  s.min_clearance = -0.4, s.min_clearance_time = 9.9, s.min_clearance_obstacle = 2;
  s.min_ground_clearance = -0.34, s.min_ground_clearance_time = 6.63;
  s.flip_time = 9.89, s.max_tilt_deg = 96.8;
  s.corridor_exit_time = 9.59, s.corridor_exit_distance = 5.01, s.max_cross_track = 150.11;
  s.space_exit_time = 12, s.space_exit_position = {410.04, 20, 30.06};
  s.min_separation = 0.53, s.min_separation_drone = 4, s.min_separation_time = 8.54;
  s.final_goal_distance = 164.03, s.closest_goal_distance = 83.43;
  std::vector<std::string> why;
  verdict_reasons(fs, VerdictLimits{}, 0.4, 39.8, 3, s, why);
  const std::vector<std::string> codes = {"obstacle_contact", "ground_contact", "drone_contact",
                                          "clearance",        "ground_clearance", "tilt",
                                          "corridor",         "space",          "separation",
                                          "not_arrived"};
  EXPECT_EQ(s.failures, codes);
  const std::vector<std::string> sentences = {
      "drone 4 hit obstacle 3 at t = 9.87 s (2 contact episode(s))",
      "drone 4 touched the ground at t = 6.61 s (1 contact episode(s))",
      "drone 4 touched drone 5 at t = 8.53 s (1 contact episode(s))",
      "drone 4 clearance -0.40 m < 0 at t = 9.90 s (obstacle 3)",
      "drone 4 ground clearance -0.34 m < 0 at t = 6.63 s",
      "drone 4 tilted beyond 70 degrees at t = 9.89 s (at most 96.8 degrees)",
      "drone 4 left its 5.00 m corridor at t = 9.59 s (cross-track 5.01 m, at most 150.11 m)",
      "drone 4 left the flying space at t = 12.00 s at (410.0, 20.0, 30.1) m",
      "drone 4 and drone 5 came 0.53 m apart (< 0.80 m, two drone radii) at t = 8.54 s",
      "drone 4 is not at its goal at the end, t = 39.8 s (164.03 m from it, closest 83.43 m, "
      "tolerance 5.00 m)"};
  EXPECT_EQ(why, sentences);
}

TEST(VerdictRulesTest, SeparationIsACodeOfBothDronesAndASentenceOfTheFirst) {
  DroneSummary a = clean_drone(), b = clean_drone();
  a.min_separation = b.min_separation = 0.5;
  a.min_separation_drone = 1, b.min_separation_drone = 0;
  std::vector<std::string> why;
  verdict_reasons(FlightSettings{}, VerdictLimits{}, 0.4, 10, 0, a, why);
  verdict_reasons(FlightSettings{}, VerdictLimits{}, 0.4, 10, 1, b, why);
  EXPECT_EQ(a.failures, std::vector<std::string>{"separation"});
  EXPECT_EQ(b.failures, std::vector<std::string>{"separation"});
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0].rfind("drone 1 and drone 2 came 0.50 m apart", 0), 0u) << why[0];
}

TEST(VerdictRulesTest, AScheduledFlightFailsOnSlipAndOnTheSchedulesSeparation) {
  // Scheduled: allowance 2.5 m, separation 20 m, so drones must keep 15 m. Drone 1 fell 3.1 m
  // off its schedule at 12.3 s and came 10 m from drone 2; drone 2 has the separation code only.
  VerdictLimits lim;
  lim.scheduled = true, lim.schedule_allowance = 2.5, lim.schedule_separation = 15;
  DroneSummary a = clean_drone(), b = clean_drone();
  a.max_schedule_slip = 3.1, a.schedule_loss_time = 12.3;
  a.min_separation = b.min_separation = 10, a.min_separation_time = b.min_separation_time = 14;
  a.min_separation_drone = 1, b.min_separation_drone = 0;
  std::vector<std::string> why;
  verdict_reasons(FlightSettings{}, lim, 0.4, 30, 0, a, why);
  verdict_reasons(FlightSettings{}, lim, 0.4, 30, 1, b, why);
  EXPECT_EQ(a.failures, (std::vector<std::string>{"schedule", "schedule_separation"}));
  EXPECT_EQ(b.failures, std::vector<std::string>{"schedule_separation"});
  const std::vector<std::string> sentences = {
      "drone 1 fell 3.10 m off its schedule at t = 12.30 s (> 2.50 m, the allowance; at most 3.10 m)",
      "drone 1 and drone 2 came 10.00 m apart (< 15.00 m, the schedule's separation less two "
      "allowances) at t = 14.00 s"};
  EXPECT_EQ(why, sentences);
  // Unscheduled, the same drones pass: 10 m is far more than two radii.
  std::vector<std::string> none;
  DroneSummary c = clean_drone();
  c.min_separation = 10, c.min_separation_drone = 1, c.max_schedule_slip = 3.1, c.schedule_loss_time = 12.3;
  verdict_reasons(FlightSettings{}, VerdictLimits{}, 0.4, 30, 0, c, none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace swarmsim
