// Lemma 3 at one vertex: the proof's bound and the statement are proved for
// j, d <= 3 under the least-used rule; the statement's i = j-1 fails literally
// whenever d > j; without the preference the bound fails and the model
// realises the schedule.
#include <gtest/gtest.h>

#include <algorithm>

#include "mrdfs/proofs/claims.hpp"
#include "mrdfs/proofs/lemma3.hpp"

namespace mrdfs::proofs {
namespace {

Lemma3Query query(unsigned j, unsigned d, Lemma3Reading reading, ChoiceRule rule, unsigned i = 0) {
  Lemma3Query q;
  q.robots = j;
  q.edges = d;
  q.reading = reading;
  q.statement_i = i;
  q.rule = rule;
  q.timeout_ms = 60000;
  return q;
}

TEST(Lemma3, ProofBoundHoldsUnderFreeDurationsUpToThree) {
  for (unsigned j = 1; j <= 3; ++j)
    for (unsigned d = 1; d <= 3; ++d) {
      const Lemma3Outcome o = check_lemma3(query(j, d, Lemma3Reading::proof, ChoiceRule::least_used));
      EXPECT_EQ(o.result.verdict, Verdict::proved) << "j=" << j << " d=" << d << "\n" << o.result.detail;
      EXPECT_FALSE(o.schedule.has_value());
    }
}

TEST(Lemma3, ProofBoundHoldsUnderSynchronisedReturns) {
  Lemma3Query q = query(3, 3, Lemma3Reading::proof, ChoiceRule::least_used);
  q.abstraction = Abstraction::synchronised_returns;
  EXPECT_EQ(check_lemma3(q).result.verdict, Verdict::proved);
}

TEST(Lemma3, StatementHoldsForEdgesUsedBySeveralRobots) {
  for (unsigned j = 2; j <= 3; ++j)
    for (unsigned d = 1; d <= 3; ++d)
      for (unsigned i = 0; i + 2 <= j; ++i)
        EXPECT_EQ(check_lemma3(query(j, d, Lemma3Reading::statement, ChoiceRule::least_used, i)).result.verdict,
                  Verdict::proved)
            << "j=" << j << " d=" << d << " i=" << i;
}

TEST(Lemma3, StatementLastIHoldsIffDegreeAtMostRobots) {
  for (unsigned j = 1; j <= 3; ++j)
    for (unsigned d = 1; d <= 3; ++d) {
      const Lemma3Outcome o =
          settle_lemma3(query(j, d, Lemma3Reading::statement, ChoiceRule::least_used, j - 1), "lemma3-statement");
      if (d <= j) {
        EXPECT_EQ(o.result.verdict, Verdict::proved) << "j=" << j << " d=" << d;
      } else {
        // i = j-1 says at most j edges are taken at all; one robot alone takes all d > j.
        ASSERT_EQ(o.result.verdict, Verdict::counterexample) << "j=" << j << " d=" << d;
        ASSERT_TRUE(o.schedule.has_value());
        unsigned used = 0;
        for (unsigned c : o.schedule->counts) used += c >= 1;
        EXPECT_GE(used, j + 1);
      }
    }
}

TEST(Lemma3, NoPreferenceBreaksTheBoundAndTheModelRealisesIt) {
  const Lemma3Outcome o =
      settle_lemma3(query(2, 2, Lemma3Reading::proof, ChoiceRule::no_preference), "lemma3-no-preference");
  ASSERT_EQ(o.result.verdict, Verdict::counterexample) << o.result.detail;
  ASSERT_TRUE(o.schedule.has_value());
  // The bound is (2, 1); without preference the two robots move as a pack: (2, 2).
  EXPECT_EQ(o.schedule->counts, (std::vector<unsigned>{2, 2}));
  const Lemma3Replay replay = replay_on_spider(*o.schedule, ChoiceRule::no_preference);
  EXPECT_TRUE(replay.realised) << replay.message;
  EXPECT_EQ(replay.counts, (std::vector<unsigned>{2, 2}));
  // The same schedule is illegal under the least-used rule.
  EXPECT_FALSE(replay_on_spider(*o.schedule, ChoiceRule::least_used).realised);
}

TEST(Lemma3, NoPreferenceWithOneEdgeOrOneRobotStillHolds) {
  EXPECT_EQ(check_lemma3(query(3, 1, Lemma3Reading::proof, ChoiceRule::no_preference)).result.verdict,
            Verdict::proved);
  EXPECT_EQ(check_lemma3(query(1, 3, Lemma3Reading::proof, ChoiceRule::no_preference)).result.verdict,
            Verdict::proved);
}

TEST(Lemma3, WorstCaseAtThreeIsReachedUnderLeastUsed) {
  // d = j = 3: counts 3,2,1 are attained (on a spider with legs 1,2,3 or similar).
  const Lemma3Outcome o =
      settle_lemma3(query(3, 3, Lemma3Reading::worst_case, ChoiceRule::least_used), "lemma3-worst-case");
  ASSERT_EQ(o.result.verdict, Verdict::counterexample) << o.result.detail;
  std::vector<unsigned> counts = o.schedule->counts;
  std::sort(counts.rbegin(), counts.rend());
  EXPECT_EQ(counts, (std::vector<unsigned>{3, 2, 1}));
}

TEST(Lemma3, WorstCaseUnreachableForFourRobotsOnTwoEdges) {
  // j = 4, d = 2: the list 4,3 is never attained under least-used, on any tree.
  EXPECT_EQ(check_lemma3(query(4, 2, Lemma3Reading::worst_case, ChoiceRule::least_used)).result.verdict,
            Verdict::proved);
  // Without the preference it is, and the model replays it.
  const Lemma3Outcome o = settle_lemma3(query(4, 2, Lemma3Reading::worst_case, ChoiceRule::no_preference),
                                        "lemma3-worst-case-no-preference");
  ASSERT_EQ(o.result.verdict, Verdict::counterexample) << o.result.detail;
  EXPECT_TRUE(replay_on_spider(*o.schedule, ChoiceRule::no_preference).realised);
}

TEST(Lemma3, RankedAndSequenceEncodingsAgree) {
  for (ChoiceRule rule : {ChoiceRule::least_used, ChoiceRule::no_preference})
    for (Abstraction abstraction : {Abstraction::free_durations, Abstraction::synchronised_returns})
      for (Lemma3Reading reading : {Lemma3Reading::statement, Lemma3Reading::proof, Lemma3Reading::worst_case})
        for (unsigned j = 1; j <= 3; ++j)
          for (unsigned d = 1; d <= 2; ++d) {
            Lemma3Query q = query(j, d, reading, rule, reading == Lemma3Reading::statement ? j - 1 : 0);
            q.abstraction = abstraction;
            q.encoding = Lemma3Encoding::ranked;
            const Verdict ranked = check_lemma3(q).result.verdict;
            q.encoding = Lemma3Encoding::sequence;
            const Verdict sequence = check_lemma3(q).result.verdict;
            EXPECT_EQ(ranked, sequence) << "j=" << j << " d=" << d << " reading " << static_cast<int>(reading)
                                        << " rule " << static_cast<int>(rule);
            EXPECT_NE(ranked, Verdict::unknown);
          }
}

TEST(Lemma3, ClaimTableRunsLemma3WithinTheLimits) {
  ProveOptions o;
  o.max_j = 2;
  o.max_d = 2;
  const Claim* claim = find_claim("lemma3-proof");
  ASSERT_NE(claim, nullptr);
  const std::vector<ProofResult> results = claim->run(o);
  ASSERT_EQ(results.size(), 4u);
  for (const ProofResult& r : results) EXPECT_EQ(r.verdict, Verdict::proved) << r.parameters;
  EXPECT_EQ(results.back().parameters, "j=2 d=2");
}

}  // namespace
}  // namespace mrdfs::proofs
