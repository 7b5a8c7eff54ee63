// Payloads, stage inputs/outputs, run contexts and diagnostics rendering.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/payload.hpp"
#include "gopla/kernel/stage.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/plans.hpp"
#include "gopla/types/request.hpp"

namespace gopla_test {
namespace {

using gopla::Payload;

TEST(Payload, HoldsOneNamedType) {
  gopla::Detections d;
  d.items.resize(2);
  const Payload p = Payload::make(d);
  EXPECT_FALSE(p.empty());
  EXPECT_EQ(p.type(), "gopla.Detections");
  EXPECT_TRUE(p.holds<gopla::Detections>());
  EXPECT_FALSE(p.holds<gopla::Plans>());
  EXPECT_EQ(p.get<gopla::Detections>().items.size(), 2u);
  try {
    (void)p.get<gopla::Plans>();
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "payload type mismatch: expected gopla.Plans, got gopla.Detections");
  }
}

TEST(Payload, EmptyPayload) {
  const Payload p;
  EXPECT_TRUE(p.empty());
  EXPECT_FALSE(p.holds<gopla::Plans>());
  try {
    (void)p.get<gopla::Plans>();
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "payload type mismatch: expected gopla.Plans, got nothing");
  }
  nlohmann::json j = 1;
  p.to_json(j);
  EXPECT_TRUE(j.is_null());
}

TEST(Payload, ToJson) {
  gopla::Request r;
  r.instruction = "left of the mug";
  r.object = "pen";
  nlohmann::json j;
  Payload::make(r).to_json(j);
  EXPECT_EQ(j["instruction"], "left of the mug");
  EXPECT_EQ(j["object"], "pen");
}

TEST(Payload, KeepAliveHoldsTheOwner) {
  auto owner = std::make_shared<int>(1);
  {
    Payload p = Payload::make(gopla::Plans{});
    p.keep_alive(owner);
    EXPECT_EQ(owner.use_count(), 2);
    Payload copy = p;
    EXPECT_EQ(owner.use_count(), 3);
  }
  EXPECT_EQ(owner.use_count(), 1);
}

// A value forwarded by another stage keeps the library that made it.
TEST(Payload, KeepAliveKeepsTheMaker) {
  auto maker = std::make_shared<int>(1);
  auto forwarder = std::make_shared<int>(2);
  Payload p = Payload::make(gopla::Plans{});
  p.keep_alive(maker);
  p.keep_alive(forwarder);
  EXPECT_EQ(maker.use_count(), 2);
  EXPECT_EQ(forwarder.use_count(), 1);
}

TEST(StageIO, PortsByName) {
  Payload request = Payload::make(gopla::Request{});
  Payload empty;
  Payload out;
  auto owner = std::make_shared<int>(0);
  gopla::StageIO io({{"request", &request}, {"plans", nullptr}, {"detections", &empty}}, {{"plans", &out}},
                    owner);
  EXPECT_TRUE(io.has_input("request"));
  EXPECT_FALSE(io.has_input("plans"));
  EXPECT_FALSE(io.has_input("detections"));
  EXPECT_FALSE(io.has_input("absent"));
  EXPECT_EQ(io.optional_input<gopla::Plans>("plans"), nullptr);
  EXPECT_NE(io.optional_input<gopla::Request>("request"), nullptr);
  try {
    (void)io.input<gopla::Plans>("plans");
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "input 'plans' is not connected or has no value");
  }
  try {
    (void)io.input_payload("absent");
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "no input port named 'absent'");
  }
  EXPECT_THROW((void)io.input<gopla::Plans>("request"), gopla::Error);  // wrong type
  io.output("plans", gopla::Plans{});
  EXPECT_TRUE(out.holds<gopla::Plans>());
  EXPECT_EQ(owner.use_count(), 3);  // `owner`, the StageIO and the output it made
  try {
    io.output("absent", gopla::Plans{});
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "no output port named 'absent'");
  }
}

TEST(RunContext, CancellationAndDeadline) {
  gopla::CancellationToken token;
  const gopla::RunContext free("s", token, std::nullopt, nullptr);
  EXPECT_FALSE(free.should_stop());
  EXPECT_NO_THROW(free.check());
  EXPECT_EQ(free.stage_id(), "s");
  const gopla::CancellationToken copy = token;  // copies share the flag
  copy.cancel();
  EXPECT_TRUE(token.cancelled());
  EXPECT_TRUE(free.should_stop());
  EXPECT_THROW(free.check(), gopla::CancelledError);

  const auto past = std::chrono::steady_clock::now() - std::chrono::milliseconds(1);
  const gopla::RunContext late("t", gopla::CancellationToken{}, past, nullptr);
  EXPECT_TRUE(late.should_stop());
  try {
    late.check();
    FAIL();
  } catch (const gopla::CancelledError& e) {
    EXPECT_STREQ(e.what(), "stage 't': deadline exceeded");
  }
  const auto future = std::chrono::steady_clock::now() + std::chrono::hours(1);
  EXPECT_FALSE(gopla::RunContext("u", gopla::CancellationToken{}, future, nullptr).should_stop());
}

TEST(Diagnostics, Rendering) {
  EXPECT_EQ((gopla::SourceLocation{"p.yaml", 3, 7}).str(), "p.yaml:3:7");
  EXPECT_EQ((gopla::SourceLocation{"", 0, 0}).str(), "<unknown>:1:1");
  EXPECT_FALSE((gopla::SourceLocation{"p.yaml", 0, 0}).known());
  gopla::Diagnostics d;
  EXPECT_FALSE(d.has_errors());
  d.warning({"a.yaml", 1, 2}, "careful");
  EXPECT_FALSE(d.has_errors());
  d.error({"a.yaml", 4, 5}, "broken");
  gopla::Diagnostics more;
  more.error({"b.yaml", 6, 1}, "also broken");
  d.append(more);
  EXPECT_EQ(d.error_count(), 2u);
  EXPECT_EQ(d.str(),
            "a.yaml:1:2: warning: careful\na.yaml:4:5: error: broken\nb.yaml:6:1: error: also broken\n");
  const gopla::ValidationError e(d);
  EXPECT_EQ(e.diagnostics().items().size(), 3u);
  EXPECT_EQ(std::string(e.what()),
            "a.yaml:1:2: warning: careful\na.yaml:4:5: error: broken\nb.yaml:6:1: error: also broken");
  EXPECT_STREQ(gopla::ValidationError(gopla::Diagnostics{}).what(), "invalid pipeline");
  // The class hierarchy decides the command's exit status.
  EXPECT_NE(dynamic_cast<const gopla::InputError*>(&e), nullptr);
}

}  // namespace
}  // namespace gopla_test
