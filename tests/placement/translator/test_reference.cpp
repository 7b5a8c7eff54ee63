// Noun phrases and their resolution: ordinals, positions, colours, synonyms, ambiguity.
#include <gtest/gtest.h>

#include "gopla/kernel/error.hpp"
#include "parser.hpp"
#include "reference.hpp"
#include "resolve.hpp"

namespace gopla::plugins::rule_based {
namespace {

Detection object(int id, const std::string& cls, const std::string& colour, double x, double y) {
  Detection d;
  d.id = id;
  d.class_name = cls;
  d.colour = colour;
  d.center = {x, y, 0.05};
  d.size = {0.1, 0.1, 0.1};
  return d;
}

class References : public ::testing::Test {
 protected:
  References()
      : table_(geometry::CategoryTable::load(geometry::CategoryTable::default_file())),
        scene_(make_scene()),
        lexicon_(table_, scene_),
        context_{lexicon_, [this](const std::string& c) { return resolver_.count(c); }},
        resolver_(lexicon_, scene_, SimilarityOptions{}, "pen") {}

  static Detections make_scene() {
    Detections s;
    s.support_min = {-0.5, -0.4};
    s.support_max = {0.5, 0.4};
    s.items = {object(1, "book", "red", -0.3, 0.0),    object(2, "book", "green", 0.0, 0.1),
               object(3, "book", "blue", 0.3, -0.2),   object(4, "mug", "blue", 0.1, -0.3),
               object(5, "laptop", "gray", -0.1, 0.3), object(6, "pen", "black", 0.4, 0.3)};
    return s;
  }

  Reference ref(const std::string& text) {
    auto r = parse_reference(tokenize(text), 0, context_);
    EXPECT_TRUE(r.has_value()) << text;
    return r.value_or(Reference{});
  }
  int resolve_one(const std::string& text) {
    const Resolved r = resolver_.resolve(ref(text));
    EXPECT_EQ(r.members.size(), 1u) << text;
    return r.members.front()->id;
  }

  geometry::CategoryTable table_;
  Detections scene_;
  Lexicon lexicon_;
  ReferenceContext context_;
  Resolver resolver_;
};

TEST_F(References, ParsesModifiers) {
  const Reference r = ref("the second book from the left");
  EXPECT_EQ(r.category, "book");
  EXPECT_EQ(r.ordinal, 2);
  ASSERT_TRUE(r.pick.has_value());
  EXPECT_EQ(r.pick->direction.x(), -1);
  EXPECT_TRUE(ref("the books").plural);
  EXPECT_EQ(ref("the blue one").colours, std::vector<std::string>{"blue"});
  EXPECT_TRUE(ref("the blue one").one);
  EXPECT_TRUE(ref("the other pens").others);
  EXPECT_TRUE(ref("the desk").support);
  EXPECT_FALSE(ref("the teapot").known);
  EXPECT_FALSE(parse_reference(tokenize("putting"), 0, context_).has_value());
  EXPECT_EQ(ref("the mug's left").possessive, Relation::Left);
  EXPECT_EQ(ref("the book on the right").position, Relation::Right);
}

TEST_F(References, OrdinalsAndPositions) {
  EXPECT_EQ(resolve_one("the second book from the left"), 2);
  EXPECT_EQ(resolve_one("the first book from the right"), 3);
  EXPECT_EQ(resolve_one("the third book"), 3);
  EXPECT_EQ(resolve_one("the last book"), 3);
  EXPECT_EQ(resolve_one("the leftmost book"), 1);
  EXPECT_EQ(resolve_one("the book on the right"), 3);
  EXPECT_EQ(resolve_one("the nearest book"), 3);
  EXPECT_EQ(resolve_one("the far book"), 2);
  EXPECT_EQ(resolve_one("the book closest to the laptop"), 2);
  EXPECT_EQ(resolve_one("the middle book"), 2);
  EXPECT_THROW((void)resolve_one("the fourth book"), InfeasibleError);
}

TEST_F(References, ColoursSynonymsAndAmbiguity) {
  EXPECT_EQ(resolve_one("the blue book"), 3);
  EXPECT_EQ(resolve_one("the novel"), 2);  // an alias; three books: the one nearest the centre
  EXPECT_EQ(resolve_one("the cup"), 4);    // no cup: the similar mug
  EXPECT_EQ(resolve_one("the computer"), 5);
  try {
    (void)resolve_one("the yellow book");
    FAIL();
  } catch (const InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "anchor_not_found");
  }
  try {
    (void)resolver_.resolve(ref("the teapot"));
    FAIL();
  } catch (const InfeasibleError& e) {
    EXPECT_NE(std::string(e.what()).find("1 book (red), 2 book (green)"), std::string::npos) << e.what();
  }
  const Resolved group = resolver_.resolve(ref("the others"));
  ASSERT_EQ(group.members.size(), 1u);
  EXPECT_EQ(group.members.front()->id, 6);
}

TEST_F(References, SeveralEqualMatchesAreChosenByTheStatedRuleOrReported) {
  // Three books: the one nearest the middle, and the choice is said.
  const Resolved chosen = resolver_.resolve(ref("the book"));
  ASSERT_EQ(chosen.members.size(), 1u);
  EXPECT_EQ(chosen.members.front()->id, 2);
  ASSERT_EQ(chosen.notes.size(), 1u);
  EXPECT_NE(chosen.notes.front().find("the one nearest the middle of the support"), std::string::npos)
      << chosen.notes.front();

  const Resolver asking(lexicon_, scene_, SimilarityOptions{}, "pen", Ambiguity::Report);
  try {
    (void)asking.resolve(ref("the book"));
    FAIL() << "no ambiguous_anchor";
  } catch (const InfeasibleError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.reason(), "ambiguous_anchor");
    EXPECT_NE(m.find("'the book' matches 3 books"), std::string::npos) << m;
    EXPECT_NE(m.find("book #1 (red) at x=-0.30 y=0.00"), std::string::npos) << m;
    EXPECT_NE(m.find("book #3 (blue) at x=0.30 y=-0.20"), std::string::npos) << m;
  }
  // What picks one is not ambiguous: a colour, an ordinal, a plural.
  EXPECT_EQ(asking.resolve(ref("the blue book")).members.front()->id, 3);
  EXPECT_EQ(asking.resolve(ref("the second book from the left")).members.front()->id, 2);
  EXPECT_EQ(asking.resolve(ref("the books")).members.size(), 3u);
}

TEST_F(References, ClausesOfAnInstruction) {
  const auto parsed =
      parse_instruction(tokenize("put the pen left of the mug and in front of the laptop"), context_);
  ASSERT_EQ(parsed.clauses.size(), 2u);
  EXPECT_EQ(parsed.clauses[0].relation, Relation::Left);
  EXPECT_EQ(parsed.clauses[1].relation, Relation::Front);
  ASSERT_EQ(parsed.mentions.size(), 1u);
  EXPECT_EQ(parsed.mentions[0].category, "pen");
  const auto between = parse_instruction(tokenize("between the red book and the laptop"), context_);
  ASSERT_EQ(between.clauses.size(), 1u);
  EXPECT_EQ(between.clauses[0].anchors.size(), 2u);
  const auto compound = parse_instruction(tokenize("behind and to the right of the mug"), context_);
  ASSERT_EQ(compound.clauses.size(), 1u);
  EXPECT_EQ(compound.clauses[0].relation, Relation::RightBehind);
}

// A recogniser's scene: classes with guesses, one segment left "object".
class RecognisedReferences : public ::testing::Test {
 protected:
  RecognisedReferences()
      : table_(geometry::CategoryTable::load(geometry::CategoryTable::default_file())),
        scene_(make_scene()),
        lexicon_(table_, scene_),
        context_{lexicon_, [this](const std::string& c) { return resolver_.count(c); }},
        resolver_(lexicon_, scene_, SimilarityOptions{}, "") {}

  static Detection guessed(int id, const std::string& cls, double x, std::vector<CategoryScore> guesses) {
    Detection d = object(id, cls, "white", x, 0);
    d.guesses = std::move(guesses);
    d.score = d.guesses.front().score;
    return d;
  }
  static Detections make_scene() {
    Detections s;
    s.support_min = {-0.5, -0.4};
    s.support_max = {0.5, 0.4};
    s.items = {guessed(2, "box", -0.3, {{"box", 0.9}, {"book", 0.05}}),
               guessed(3, "box", 0.0, {{"box", 0.4}, {"tin", 0.3}}),  // a fragment, unsure
               guessed(4, "object", 0.3, {{"tin", 0.35}, {"bowl", 0.3}, {"box", 0.1}})};
    return s;
  }
  int resolve_one(const std::string& text, std::vector<std::string>* notes = nullptr) {
    const auto r = parse_reference(tokenize(text), 0, context_);
    EXPECT_TRUE(r.has_value()) << text;
    const Resolved out = resolver_.resolve(r.value_or(Reference{}));
    EXPECT_EQ(out.members.size(), 1u) << text;
    if (notes != nullptr) *notes = out.notes;
    return out.members.front()->id;
  }

  geometry::CategoryTable table_;
  Detections scene_;
  Lexicon lexicon_;
  ReferenceContext context_;
  Resolver resolver_;
};

TEST_F(RecognisedReferences, TheLikeliestOfACategoryIsTaken) {
  // Both boxes are named box, but 3 scores under half of 2's: not a second box.
  std::vector<std::string> notes;
  EXPECT_EQ(resolve_one("the box", &notes), 2);
  EXPECT_TRUE(notes.empty()) << notes.front();
}

TEST_F(RecognisedReferences, AGuessNamesWhatNoClassDoes) {
  std::vector<std::string> notes;
  EXPECT_EQ(resolve_one("the bowl", &notes), 4);  // "object", whose second guess is bowl
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("bowl 0.30"), std::string::npos) << notes[0];
  EXPECT_EQ(resolve_one("the tin"), 4);  // its first guess, below the detector's threshold
}

TEST_F(RecognisedReferences, NotFoundListsTheGuesses) {
  try {
    (void)resolve_one("the mug");
    FAIL();
  } catch (const InfeasibleError& e) {
    EXPECT_EQ(e.reason(), "anchor_not_found");
    EXPECT_NE(std::string(e.what()).find("4 object (white) [maybe tin 0.35, bowl 0.30, box 0.10]"),
              std::string::npos)
        << e.what();
  }
}

// `text` parsed as a reference and resolved among `scene`'s detections.
Resolved resolve_in(const Lexicon& lexicon, const Detections& scene, const SimilarityOptions& options,
                    const std::string& text) {
  const Resolver resolver(lexicon, scene, options, "");
  const ReferenceContext context{lexicon, [&](const std::string& c) { return resolver.count(c); }};
  const auto r = parse_reference(tokenize(text), 0, context);
  EXPECT_TRUE(r.has_value()) << text;
  return resolver.resolve(r.value_or(Reference{}));
}

// Two segments named tin, both likely enough to be a tin: the likelier is
// taken, though the other stands nearer the middle; a position still chooses.
TEST(RecognisedReferences2, OfTwoNamedTheSameTheLikeliestUnlessAPositionSays) {
  const auto table = geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  Detections scene;
  scene.support_min = {-0.5, -0.4};
  scene.support_max = {0.5, 0.4};
  auto detection = [](int id, double x, double score) {
    Detection d = object(id, "tin", "red", x, 0);
    d.guesses = {{"tin", score}, {"can", 1 - score}};
    d.score = score;
    return d;
  };
  scene.items = {detection(2, 0.02, 0.6), detection(3, 0.4, 0.9)};
  const Lexicon lexicon(table, scene);
  auto resolve = [&](const std::string& text) { return resolve_in(lexicon, scene, {}, text); };
  const Resolved plain = resolve("the tin");
  ASSERT_EQ(plain.members.size(), 1u);
  EXPECT_EQ(plain.members.front()->id, 3);
  ASSERT_FALSE(plain.notes.empty());
  EXPECT_NE(plain.notes.back().find("the likeliest (0.90)"), std::string::npos) << plain.notes.back();
  EXPECT_EQ(resolve("the left tin").members.front()->id, 2);
  // Equally likely: the one nearest the middle, as with labels.
  scene.items[1].guesses = {{"tin", 0.6}, {"can", 0.4}};
  const Lexicon same_lexicon(table, scene);
  const Resolved tie = resolve_in(same_lexicon, scene, {}, "the tin");
  ASSERT_EQ(tie.members.size(), 1u);
  EXPECT_EQ(tie.members.front()->id, 2);
  EXPECT_NE(tie.notes.back().find("nearest the middle"), std::string::npos) << tie.notes.back();
}

// Guessed only: two unnamed segments both give "canister" a little; the
// likeliest stands for it, a position chooses between them, and a guess
// under least_guess names nothing.
TEST(GuessedReferences, APositionChoosesAmongGuessesElseTheLikeliest) {
  const auto table = geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  Detections scene;
  scene.support_min = {-0.5, -0.4};
  scene.support_max = {0.5, 0.4};
  auto detection = [](int id, const std::string& cls, double x, std::vector<CategoryScore> guesses) {
    Detection d = object(id, cls, "white", x, 0);
    d.guesses = std::move(guesses);
    return d;
  };
  scene.items = {detection(2, "object", -0.3, {{"can", 0.6}, {"canister", 0.03}}),
                 detection(3, "object", 0.3, {{"can", 0.5}, {"canister", 0.04}}),
                 detection(4, "box", 0.0, {{"box", 0.9}, {"canister", 0.001}})};
  const Lexicon lexicon(table, scene);
  SimilarityOptions options;
  options.least_guess = 0.01;
  auto resolve = [&](const std::string& text) { return resolve_in(lexicon, scene, options, text); };
  const Resolved plain = resolve("the canister");
  ASSERT_EQ(plain.members.size(), 1u);
  EXPECT_EQ(plain.members.front()->id, 3);  // 0.04 against 0.03; the box's 0.001 is under half
  EXPECT_TRUE(plain.by_guess);
  EXPECT_EQ(resolve("the left canister").members.front()->id, 2);
  EXPECT_EQ(resolve("the right canister").members.front()->id, 3);

  options.least_guess = 0.05;  // the default: no segment gives canister that much
  const Resolver strict(lexicon, scene, options, "");
  const ReferenceContext strict_context{lexicon, [&](const std::string& c) { return strict.count(c); }};
  const auto r = parse_reference(tokenize("the canister"), 0, strict_context);
  ASSERT_TRUE(r.has_value());
  bool guessed = false;  // not found, or another category by WordNet: no guess stands for it
  try {
    guessed = strict.resolve(*r).by_guess;
  } catch (const InfeasibleError&) {
  }
  EXPECT_FALSE(guessed);
}

// similar_guesses: a guess of a similar category counts, weighed by how well
// it stands for the one asked for; without it only the asked category's own
// guess does.
TEST(GuessedReferences, SimilarGuessesCountByTheirSimilarity) {
  const auto table = geometry::CategoryTable::load(geometry::CategoryTable::default_file());
  Detections scene;
  scene.support_min = {-0.5, -0.4};
  scene.support_max = {0.5, 0.4};
  auto detection = [](int id, double x, std::vector<CategoryScore> guesses) {
    Detection d = object(id, "object", "white", x, 0);
    d.guesses = std::move(guesses);
    return d;
  };
  scene.items = {detection(2, -0.3, {{"can", 0.6}, {"spoon", 0.01}}),
                 detection(3, 0.3, {{"spoon", 0.9}, {"canister", 0.04}})};
  const Lexicon lexicon(table, scene);
  SimilarityOptions options;
  options.least_guess = 0.01;
  EXPECT_EQ(lexicon.stands_for("canister", "canister", options), 1.0);
  EXPECT_EQ(lexicon.stands_for("canister", "spoon", options), 0.0);
  const double similar = lexicon.stands_for("canister", "can", options);
  ASSERT_GE(similar, options.synonym_threshold) << "the premise: a can stands for a canister";

  const Resolved plain = resolve_in(lexicon, scene, options, "the canister");
  ASSERT_EQ(plain.members.size(), 1u);
  EXPECT_EQ(plain.members.front()->id, 3);  // its own 0.04; the can counts nothing

  options.similar_guesses = true;
  const Resolved weighed = resolve_in(lexicon, scene, options, "the canister");
  ASSERT_EQ(weighed.members.size(), 1u);
  EXPECT_EQ(weighed.members.front()->id, 2);  // 0.6 x similarity against 0.04
  EXPECT_TRUE(weighed.by_guess);
  bool noted = false;
  for (const std::string& n : weighed.notes) noted = noted || n.find("similar category") != std::string::npos;
  EXPECT_TRUE(noted);
}

}  // namespace
}  // namespace gopla::plugins::rule_based
