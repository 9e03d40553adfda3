// One wait on several readers (pipeline/reader.h AnyReaderWait): it wakes for data on any
// of them, the readers' own waits keep working beside it, and it times out when none has
// data. Real DDS in one process (shared memory, intra-process delivery). DDS domains 212, 213 (ctest runs the cases
// side by side).
#include <gtest/gtest.h>

#include <chrono>

#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"
#include "tests/integration/dds_test_support.h"

namespace vpf {
namespace {

using std::chrono::milliseconds;

struct Topics {
  explicit Topics(Participant& p) : observations(p), results(p), observation_writer(p), result_writer(p) {}
  Reader<msg::Observation> observations;
  Reader<msg::StepResult> results;
  Writer<msg::Observation> observation_writer;
  Writer<msg::StepResult> result_writer;
};

TEST(AnyReaderWait, WakesForDataOnAnyOfItsReadersAndTimesOutWithoutData) {
  Participant participant(testing::test_dds(212));
  Topics t(participant);
  ASSERT_TRUE(t.results.wait_for_writers(1, milliseconds(5000)));
  ASSERT_TRUE(t.observations.wait_for_writers(1, milliseconds(5000)));
  AnyReaderWait any({&t.observations.core(), &t.results.core()});
  EXPECT_FALSE(any.wait(milliseconds(100))) << "nothing was written";

  msg::StepResult result;
  result.key().step(7);
  t.result_writer.write(result);  // the second reader only
  ASSERT_TRUE(any.wait(milliseconds(5000)));
  Sample<msg::Observation> no_observation;
  EXPECT_FALSE(t.observations.take_one(no_observation, milliseconds(0)));
  Sample<msg::StepResult> taken;
  ASSERT_TRUE(t.results.take_one(taken, milliseconds(0)));
  EXPECT_EQ(taken.data.key().step(), 7u);
  EXPECT_FALSE(any.wait(milliseconds(100))) << "everything was taken";
}

TEST(AnyReaderWait, TheReadersOwnWaitsWorkBesideIt) {
  Participant participant(testing::test_dds(213));
  Topics t(participant);
  ASSERT_TRUE(t.observations.wait_for_writers(1, milliseconds(5000)));
  AnyReaderWait any({&t.observations.core(), &t.results.core()});
  msg::Observation observation;
  observation.key().step(3);
  t.observation_writer.write(observation);
  Sample<msg::Observation> taken;
  ASSERT_TRUE(t.observations.take_one(taken, milliseconds(5000)));  // its own wait set
  EXPECT_EQ(taken.data.key().step(), 3u);
  observation.key().step(4);
  t.observation_writer.write(observation);
  EXPECT_TRUE(any.wait(milliseconds(5000)));
  ASSERT_TRUE(t.observations.take_one(taken, milliseconds(0)));
  EXPECT_EQ(taken.data.key().step(), 4u);
}

}  // namespace
}  // namespace vpf
