// model-eval's JSON against the library, through the URDF coordinate map, and its errors.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>

#include "common/json_read.h"
#include "model/model.h"
#include "support/random_state.h"
#include "support/run_command.h"
#include "urdf/urdf_coordinates.h"

namespace biped {
namespace {

std::string list(const Vec7<double>& v) {
  std::string s;
  char buf[40];
  for (int i = 0; i < 7; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? "," : "", v[i]);
    s += buf;
  }
  return s;
}

TEST(ModelEval, JsonRoundTripsAgainstLibrary) {
  test::StateSampler sampler(51);
  const Mat7<double> T = urdf::modelFromUrdf();
  for (int n = 0; n < 10; ++n) {
    const test::RandomState s = sampler.next();  // in URDF coordinates
    const double p = sampler.uniform(0.0, 0.4);
    char payload[32];
    std::snprintf(payload, sizeof payload, "%.17g", p);
    const test::CommandResult r = test::runCommand(std::string(MODEL_EVAL_BIN) + " --payload-kg " + payload + " --q " +
                                                   list(s.q) + " --qd " + list(s.qd));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json doc = nlohmann::json::parse(r.output);

    const Vec7<double> q = T * s.q, qd = T * s.qd;
    const LinkTrig<double> t(q, qd);
    const DynamicsTerms<double> d = computeDynamicsTerms<double>(t);
    const Mat7<double> M = T.transpose() * d.M(p) * T;
    const Vec7<double> h = T.transpose() * d.h(p), G = T.transpose() * d.G(p);

    const std::vector<double> jm = doc.at("M").get<std::vector<double>>();
    ASSERT_EQ(jm.size(), 49u);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) EXPECT_DOUBLE_EQ(jm[7 * i + j], M(i, j));
    const std::vector<double> jh = doc.at("h").get<std::vector<double>>(), jg = doc.at("G").get<std::vector<double>>();
    ASSERT_EQ(jh.size(), 7u);
    ASSERT_EQ(jg.size(), 7u);
    for (int i = 0; i < 7; ++i) {
      EXPECT_DOUBLE_EQ(jh[i], h[i]);
      EXPECT_DOUBLE_EQ(jg[i], G[i]);
    }
    EXPECT_DOUBLE_EQ(doc.at("kinetic_energy").get<double>(), kineticEnergy<double>(q, qd, p));
    EXPECT_DOUBLE_EQ(doc.at("potential_energy").get<double>(), potentialEnergy<double>(q, p));
    const std::vector<double> hand = doc.at("hand_position").get<std::vector<double>>();
    const Vec2<double> hand_lib = pointPosition<double>(pinned::kHand, t);
    ASSERT_EQ(hand.size(), 3u);
    EXPECT_DOUBLE_EQ(hand[0], hand_lib[0]);
    EXPECT_EQ(hand[1], 0.0);
    EXPECT_DOUBLE_EQ(hand[2], hand_lib[1]);
    const std::vector<double> foot = doc.at("swing_foot_position").get<std::vector<double>>();
    ASSERT_EQ(foot.size(), 3u);
    EXPECT_DOUBLE_EQ(foot[2], pointPosition<double>(pinned::kSwingToe, t)[1]);
  }
}

TEST(ModelEval, BadInputExitsWithCode2) {
  const std::string bin = MODEL_EVAL_BIN;
  const char* bad[] = {
      " --q 1,2,3",                          // wrong count
      " --q 0,0,0,0,0,0,nan",                // NaN
      " --q 0,0,0,0,0,0,inf",                // infinite
      " --q 0,0,0,0,0,0,0 --frobnicate 1",   // unknown flag
      " --q 0,0,0,0,0,0,x",                  // not a number
      "",                                    // --q missing
      " --q 0,0,0,0,0,0,0 --payload-kg -1",  // negative payload
      " --q 0,0,0,0,0,0,0 --qd 1,2",         // wrong rate count
      " --q",                                // missing value
  };
  for (const char* args : bad) {
    const test::CommandResult r = test::runCommand(bin + args + " 2>/dev/null");
    EXPECT_EQ(r.exit_code, 2) << "args:" << args;
    EXPECT_TRUE(r.output.empty()) << "args:" << args;
  }
  EXPECT_EQ(test::runCommand(bin + " --help").exit_code, 0);
}

}  // namespace
}  // namespace biped
