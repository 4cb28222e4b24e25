// The long tier of Lemma 3 (label slow): the proof's bound and the statement's
// multiply-used part for j, d <= 4, Fig. 3's worst case 4,3,2,1 (unreachable
// under least-used, reached without preference), and the no-preference
// counterexample at d = j = 4, with the model replaying it.
#include <gtest/gtest.h>

#include "mrdfs/proofs/claims.hpp"
#include "mrdfs/proofs/lemma3.hpp"

namespace mrdfs::proofs {
namespace {

TEST(Lemma3Slow, ProofBoundProvedUpToFour) {
  for (unsigned j = 1; j <= 4; ++j)
    for (unsigned d = 1; d <= 4; ++d) {
      Lemma3Query q;
      q.robots = j;
      q.edges = d;
      q.timeout_ms = 600000;
      const Lemma3Outcome o = settle_lemma3(q, "lemma3-proof");
      EXPECT_EQ(o.result.verdict, Verdict::proved) << "j=" << j << " d=" << d << ": " << o.result.detail;
    }
}

TEST(Lemma3Slow, StatementForSeveralRobotsProvedAtFour) {
  for (unsigned i = 0; i + 2 <= 4; ++i) {
    Lemma3Query q;
    q.robots = 4;
    q.edges = 4;
    q.reading = Lemma3Reading::statement;
    q.statement_i = i;
    q.timeout_ms = 600000;
    EXPECT_EQ(settle_lemma3(q, "lemma3-statement").result.verdict, Verdict::proved) << "i=" << i;
  }
}

TEST(Lemma3Slow, WorstCaseFourThreeTwoOneNeverAttained) {
  // Fig. 3's worst case for d = j = 4 is unreachable under least-used on every tree.
  Lemma3Query q;
  q.robots = 4;
  q.edges = 4;
  q.reading = Lemma3Reading::worst_case;
  q.timeout_ms = 600000;
  EXPECT_EQ(check_lemma3(q).result.verdict, Verdict::proved);
  q.rule = ChoiceRule::no_preference;
  const Lemma3Outcome o = settle_lemma3(q, "lemma3-worst-case-no-preference");
  ASSERT_EQ(o.result.verdict, Verdict::counterexample) << o.result.detail;
  EXPECT_TRUE(replay_on_spider(*o.schedule, ChoiceRule::no_preference).realised);
}

TEST(Lemma3Slow, NoPreferenceCounterexampleAtFourReplays) {
  Lemma3Query q;
  q.robots = 4;
  q.edges = 4;
  q.rule = ChoiceRule::no_preference;
  q.timeout_ms = 600000;
  const Lemma3Outcome o = settle_lemma3(q, "lemma3-no-preference");
  ASSERT_EQ(o.result.verdict, Verdict::counterexample) << o.result.detail;
  ASSERT_TRUE(o.schedule.has_value());
  EXPECT_TRUE(replay_on_spider(*o.schedule, ChoiceRule::no_preference).realised);
}

}  // namespace
}  // namespace mrdfs::proofs
