// The tokeniser and the relation phrase table.
#include <gtest/gtest.h>

#include "phrases.hpp"
#include "text.hpp"

namespace gopla::plugins::rule_based {
namespace {

std::string joined(const std::string& s) {
  const Tokens t = tokenize(s);
  return join(t, 0, t.size());
}

TEST(Tokenizer, NormalisesPunctuationContractionsAndGluedWords) {
  EXPECT_EQ(joined("I'm left-handed; put it infront of the 2nd mug!"),
            "i am left handed; put it in front of the second mug.");
  EXPECT_EQ(joined("To the mug\xE2\x80\x99s left, please"), "to the mug's left, please");
  EXPECT_EQ(joined("right next to the left-most bottle"), "next to the leftmost bottle");
  EXPECT_EQ(joined("to the right behind"), "to the right behind");  // "right" owned by "the" stays
  EXPECT_EQ(joined("diagonally behind"), "behind");
}

TEST(Tokenizer, SingularAndPluralForms) {
  EXPECT_EQ(singular_forms("knives").front(), "knife");
  EXPECT_EQ(singular_forms("boxes").front(), "box");
  EXPECT_EQ(singular_forms("bottles").front(), "bottle");
  EXPECT_EQ(singular_forms("mice").front(), "mouse");
  EXPECT_EQ(plural_forms("glass").front(), "glasses");
  EXPECT_EQ(plural_forms("battery").front(), "batteries");
  EXPECT_EQ(colour_word("grey"), "gray");
  EXPECT_EQ(colour_word("mug"), "");
}

// The first (longest) phrase at the start of `text`.
const PhraseEntry* first(const std::string& text) {
  const auto m = match_phrases(tokenize(text), 0);
  return m.empty() ? nullptr : m.front();
}

TEST(PhraseTable, RelationPhrasings) {
  const std::vector<std::pair<std::string, Relation>> cases{
      {"to the left of", Relation::Left},
      {"on the left side of", Relation::Left},
      {"left of", Relation::Left},
      {"on the left-hand side of", Relation::Left},
      {"to the right of", Relation::Right},
      {"at the right end of", Relation::Right},
      {"in front of", Relation::Front},
      {"before", Relation::Front},
      {"closer to me than", Relation::Front},
      {"behind", Relation::Behind},
      {"in back of", Relation::Behind},
      {"at the back of", Relation::Behind},
      {"on the far side of", Relation::Behind},
      {"to the front left of", Relation::LeftFront},
      {"at the back right corner of", Relation::RightBehind},
      {"on top of", Relation::On},
      {"onto", Relation::On},
      {"above", Relation::On}};
  for (const auto& [text, relation] : cases) {
    const auto* e = first(text);
    ASSERT_NE(e, nullptr) << text;
    EXPECT_EQ(e->words.size(), tokenize(text).size()) << text;
    ASSERT_TRUE(e->relation.has_value()) << text;
    EXPECT_EQ(*e->relation, relation) << text;
    EXPECT_TRUE(e->closed) << text;
  }
}

TEST(PhraseTable, KindsOpenPhrasesAndHandedness) {
  EXPECT_EQ(first("next to")->kind, PhraseKind::Near);
  EXPECT_EQ(first("beside")->kind, PhraseKind::Near);
  EXPECT_EQ(first("close to")->kind, PhraseKind::Near);
  EXPECT_TRUE(first("by")->weak);
  EXPECT_EQ(first("between")->kind, PhraseKind::Between);
  EXPECT_EQ(first("where")->kind, PhraseKind::With);
  EXPECT_EQ(first("under")->kind, PhraseKind::Unsupported);
  EXPECT_FALSE(first("on the left")->closed);
  EXPECT_TRUE(first("left")->bare);
  const auto* hand = first("left-handed");
  ASSERT_EQ(hand->kind, PhraseKind::Hand);
  EXPECT_EQ(*hand->hand, Hand::Left);
  EXPECT_EQ(*first("my right hand")->hand, Hand::Right);
  // A relation that mentions a hand is still the relation.
  EXPECT_EQ(first("left hand side of")->kind, PhraseKind::Direction);
}

TEST(PhraseTable, CombinesCrossingDirectionsOnly) {
  EXPECT_EQ(combine(Relation::Behind, Relation::Right), Relation::RightBehind);
  EXPECT_EQ(combine(Relation::Left, Relation::Front), Relation::LeftFront);
  EXPECT_FALSE(combine(Relation::Left, Relation::Right).has_value());
  EXPECT_FALSE(combine(Relation::LeftFront, Relation::Behind).has_value());
  EXPECT_FALSE(combine(Relation::On, Relation::Left).has_value());
}

}  // namespace
}  // namespace gopla::plugins::rule_based
