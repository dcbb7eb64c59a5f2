// findContactNodeProblem: the one contact check of the core and the model plugins.
#include <gtest/gtest.h>

#include "softafford/contact_nodes.hpp"

namespace softafford {
namespace {

TEST(ContactNodes, AValidListHasNoProblem) {
  EXPECT_FALSE(findContactNodeProblem({3, 7, 0}, 10, {1, 2}).has_value());
  EXPECT_FALSE(findContactNodeProblem({}, 10, {1, 2}).has_value());
}

TEST(ContactNodes, EachProblemIsFoundAndNamed) {
  const auto range = findContactNodeProblem({3, 10}, 10, {});
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->kind, ContactNodeProblem::Kind::OutOfRange);
  EXPECT_EQ(range->index, 1u);
  EXPECT_EQ(range->message(), "contact node 10 is out of range (mesh has 10 nodes)");
  EXPECT_EQ(findContactNodeProblem({-1}, 10, {})->kind, ContactNodeProblem::Kind::OutOfRange);

  const auto fixed = findContactNodeProblem({3, 2}, 10, {5, 2});  // fixed in any order
  ASSERT_TRUE(fixed.has_value());
  EXPECT_EQ(fixed->kind, ContactNodeProblem::Kind::Fixed);
  EXPECT_EQ(fixed->index, 1u);
  EXPECT_EQ(fixed->message(), "contact node 2 is a fixed node");

  const auto twice = findContactNodeProblem({4, 6, 8, 6}, 10, {});
  ASSERT_TRUE(twice.has_value());
  EXPECT_EQ(twice->kind, ContactNodeProblem::Kind::Repeated);
  EXPECT_EQ(twice->index, 3u);
  EXPECT_EQ(twice->first, 1u);
  EXPECT_EQ(twice->message(), "contact node 6 is listed twice");
}

TEST(ContactNodes, TheFirstFailingContactInListOrderIsReported) {
  // Contact 1 repeats contact 0, contact 2 is fixed: contact 1 is reported.
  const auto p = findContactNodeProblem({4, 4, 2}, 10, {2});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, ContactNodeProblem::Kind::Repeated);
  EXPECT_EQ(p->index, 1u);
  // A fixed node listed twice is reported as fixed, at its first listing.
  const auto q = findContactNodeProblem({5, 2, 2}, 10, {2});
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(q->kind, ContactNodeProblem::Kind::Fixed);
  EXPECT_EQ(q->index, 1u);
}

}  // namespace
}  // namespace softafford
