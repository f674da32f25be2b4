// Invalid decks: every error class names the right file, line, column and key. Line and column
// numbers are those a user sees in an editor (1-based; the column of the first character).
#include <gtest/gtest.h>

#include <map>

#include "hvi/deck/parser.hpp"
#include "deck_test_support.hpp"

namespace hvi::deck {
namespace {

// The text of a raw string literal written from its second line on, so that the line numbers in
// these tests are the ones shown in the literal.
std::string lines(const char* text) { return std::string(text).substr(1); }

struct Expected {
  std::string file;
  int line;
  int column;
  std::string key;
  std::string message;  // a part of the message
};

void expect_error(const Files& files, const Expected& expected, const ParseOptions& options = {}) {
  expect_input_error([&] { parse_deck("deck.toml", memory_reader(files), options); },
                     {expected.file, expected.line, expected.column, expected.key, expected.message});
}

void expect_deck_error(const std::string& deck, const Expected& expected) {
  expect_error({{"deck.toml", deck}}, expected);
}

// A valid deck; the tests below change one line of it (line numbers as in this literal).
const char* const kValidDeck = R"(
[run]
end_time = 1e-5

[[material]]
name = "copper"
density = 8960
elastic = { shear_modulus = 46e9 }
eos = { kind = "mie_gruneisen", c0 = 3940, s1 = 1.489, gamma0 = 2.02 }
strength = { kind = "elastic" }

[[body]]
name = "bar"
material = "copper"
spacing = 1e-3
shape = { kind = "sphere", radius = 0.01 }
)";

// kValidDeck with its lines `first` to `last` replaced by `text` (which may hold several lines).
std::string valid_deck_with(int first, int last, const std::string& text) {
  std::string deck = lines(kValidDeck);
  std::size_t begin = 0;
  for (int line = 1; line < first; ++line) begin = deck.find('\n', begin) + 1;
  std::size_t end = begin;
  for (int line = first; line < last; ++line) end = deck.find('\n', end) + 1;
  end = deck.find('\n', end);
  return deck.replace(begin, end - begin, text);
}

std::string valid_deck_with(int number, const std::string& text) {
  return valid_deck_with(number, number, text);
}

// The copper of kValidDeck (lines 6 to 9) taken from an include file instead.
std::string valid_deck_including(const std::string& include) {
  return valid_deck_with(6, 9, "include = \"" + include + "\"");
}

TEST(DeckErrors, ValidDeckIsValid) {
  EXPECT_NO_THROW(parse_deck("deck.toml", memory_reader({{"deck.toml", lines(kValidDeck)}})));
}

TEST(DeckErrors, CannotReadDeck) {
  try {
    parse_deck("missing.toml", memory_reader({}));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, "missing.toml");
    EXPECT_EQ(error.message(), "cannot read deck file");
  }
}

TEST(DeckErrors, TomlSyntaxErrorShowsTheLineWithACaretAndTheKey) {
  expect_deck_error(valid_deck_with(2, "end_time = = 1e-5"),
                    {"deck.toml", 2, 12, "run.end_time", "could not determine value type\n  end_time = = 1e-5\n             ^"});
}

TEST(DeckErrors, TomlSyntaxErrorCaretKeepsTabsAndNamesTheTableArrayKey) {
  // Line 14 of the deck is in [[body]]; a tab before the key stays a tab under it, so the caret sits
  // under the second '=' in any terminal.
  expect_deck_error(valid_deck_with(14, "\tspacing = = 1e-3"),
                    {"deck.toml", 14, 12, "body.spacing", "could not determine value type\n  \tspacing = = 1e-3\n  \t          ^"});
}

TEST(DeckErrors, CharacterBeyondAsciiOutsideStringsAndCommentsIsASyntaxError) {
  // toml++ 3.3 reaches __builtin_unreachable on U+00A1-U+0499 here (tests/fuzz found it): hvi
  // refuses the text before toml++ sees it. The caret counts code points, not bytes.
  expect_deck_error(valid_deck_with(2, "end_time = 1e-5 \u00e9"),
                    {"deck.toml", 2, 17, "run.end_time",
                     "unexpected character '\u00e9': TOML allows characters beyond ASCII only in strings and "
                     "comments\n  end_time = 1e-5 \u00e9\n                  ^"});
  expect_deck_error(valid_deck_with(1, "[\u039a]"), {"deck.toml", 1, 2, "", "unexpected character '\u039a'"});
}

TEST(DeckErrors, CharactersBeyondAsciiInStringsAndCommentsAreFine) {
  const std::string deck = "title = \"\u039a\u00e9 \\\" \u00e9\"  # \u00fc\n" +
                           valid_deck_with(2, "end_time = 1e-5  # 10 \u00b5s\n# '\"\u00e9") +
                           "\n[[detonation]]\nbody = 'caf\u00e9'\npoint = [0, 0, 0]\n";
  // Parsed past the strings and comments: the only error is the detonation's unknown body name.
  try {
    parse_deck("deck.toml", memory_reader({{"deck.toml", deck}}));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_NE(error.message().find("caf\u00e9"), std::string::npos) << error.what();
    EXPECT_EQ(error.message().find("unexpected character"), std::string::npos) << error.what();
  }
}

// The InputError parse_deck throws for `deck`, which must throw one.
InputError deck_error(const std::string& deck) {
  try {
    parse_deck("deck.toml", memory_reader({{"deck.toml", deck}}));
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("none");
}

// Every code point U+0080-U+FFFF but the surrogates, in UTF-8.
std::string every_bmp_character_beyond_ascii() {
  std::string text;
  for (char32_t c = 0x80; c < 0x10000; ++c) {
    if (c >= 0xD800 && c <= 0xDFFF) continue;
    if (c < 0x800) {
      text += static_cast<char>(0xC0 | (c >> 6));
    } else {
      text += static_cast<char>(0xE0 | (c >> 12));
      text += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    }
    text += static_cast<char>(0x80 | (c & 0x3F));
  }
  return text;
}

TEST(DeckErrors, EveryCharacterBeyondAsciiInAStringOrKeyComesBackAsWritten) {
  // hvi hands toml++ 3.3 these characters moved to plane 16 (src/deck/toml_unicode.hpp) and moves
  // them back: the unknown body name and the unknown quoted key must come back byte for byte.
  const std::string all = every_bmp_character_beyond_ascii();
  const std::string detonation = "\n[[detonation]]\npoint = [0, 0, 0]\nbody = ";
  const std::string basic = "\"" + all + "\"", literal = "'" + all + "'", multi_line = "'''" + all + "'''";
  for (const std::string& quoted : {basic, literal, multi_line}) {
    const InputError error = deck_error(valid_deck_with(2, "end_time = 1e-5") + detonation + quoted + "\n");
    EXPECT_NE(error.message().find(all), std::string::npos) << quoted.substr(0, 3);
  }
  const InputError error = deck_error(valid_deck_with(2, "\"caf\u00e9\u039a\" = 1"));
  EXPECT_EQ(error.key(), "run.caf\u00e9\u039a") << error.what();
}

TEST(DeckErrors, CharacterBeyondAsciiAfterALineEndingBackslashIsKept) {
  // toml++ 3.3 asks whether the first character after a line-ending backslash is whitespace, with
  // undefined behaviour for U+00A1-U+0499 (tests/fuzz found it); TOML makes it the string's first.
  const InputError error = deck_error(valid_deck_with(2, "end_time = 1e-5") +
                                      "\n[[detonation]]\npoint = [0, 0, 0]\nbody = \"\"\"\\\n  caf\u00e9\"\"\"\n");
  EXPECT_NE(error.message().find("'caf\u00e9'"), std::string::npos) << error.what();
}

TEST(DeckErrors, EscapedCharacterBeyondAsciiIsAnUnknownEscape) {
  const InputError error = deck_error(valid_deck_with(2, "end_time = 1e-5") + "\ntitle = \"\"\"\\\u00e9\"\"\"\n");
  EXPECT_EQ(error.where().line, 17) << error.what();
  EXPECT_NE(error.message().find("escape"), std::string::npos) << error.what();
  EXPECT_EQ(error.message().find('\xF4'), std::string::npos) << "a plane-16 character leaked: " << error.what();
}

TEST(DeckErrors, TextThatIsNotUtf8IsRefusedAtTheByte) {
  // Latin-1 "é", an overlong '/', an encoded surrogate, a sequence cut short.
  for (const std::string bad : {"\xE9", "\xC0\xAF", "\xED\xA0\x80", "\xE2\x82"})
    expect_deck_error(valid_deck_with(2, "end_time = 1e-5 # " + bad),
                      {"deck.toml", 2, 19, "", "the text is not UTF-8 here"});
}

TEST(DeckErrors, PlaneSixteenCharactersAreRefused) {
  expect_deck_error(valid_deck_with(2, "end_time = 1e-5 # \xF4\x80\x80\x80"), {"deck.toml", 2, 19, "run.end_time", "plane 16"});
}

TEST(DeckErrors, AByteOrderMarkIsNotPartOfTheText) {
  const std::string deck = "\xEF\xBB\xBF" + valid_deck_with(2, "end_time = 1e-5");
  EXPECT_NO_THROW(parse_deck("deck.toml", memory_reader({{"deck.toml", deck}})));
}

TEST(DeckErrors, TomlSyntaxErrorInAHeaderNamesNoKey) {
  expect_deck_error(valid_deck_with(1, "[run"), {"deck.toml", 1, 5, "", "expected ']'"});
}

TEST(DeckErrors, UnknownKeyWithDidYouMean) {
  expect_deck_error(
      valid_deck_with(14, "spacng = 1e-3"),
      {"deck.toml", 14, 1, "body.spacng", "unknown key 'spacng' in [[body]] 'bar'; did you mean 'spacing'?"});
}

TEST(DeckErrors, UnknownKeyInInlineTableWithHint) {
  expect_deck_error(valid_deck_with(15, "shape = { kind = \"sphere\", radus = 0.01 }"),
                    {"deck.toml", 15, 28, "shape.radus", "did you mean 'radius'?"});
}

TEST(DeckErrors, UnknownTopLevelKey) {
  expect_deck_error(valid_deck_with(1, "[runn]"),
                    {"deck.toml", 1, 2, "runn", "unknown key 'runn' in the deck; did you mean 'run'?"});
}

TEST(DeckErrors, UnknownKeyWithoutCloseMatchHasNoHint) {
  try {
    parse_deck("deck.toml",
               memory_reader({{"deck.toml", valid_deck_with(14, "spacing = 1e-3\nzzzzzz = 1")}}));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(), "unknown key 'zzzzzz' in [[body]] 'bar'");
  }
}

TEST(DeckErrors, UnknownKeyInIncludedMaterialFile) {
  const std::string deck = valid_deck_including("materials/cu.toml");
  const std::string material = lines(R"(
name = "cu"
density = 8960
[elastic]
shear_modulus = 46e9
[eos]
kind = "mie_gruneisen"
c0 = 3940
s1 = 1.489
gama0 = 2.02
)");
  expect_error({{"deck.toml", deck}, {"materials/cu.toml", material}},
               {"materials/cu.toml", 9, 1, "eos.gama0",
                "unknown key 'gama0' in 'eos' of material file 'materials/cu.toml'; did you mean 'gamma0'?"});
}

TEST(DeckErrors, SyntaxErrorInIncludedFilePointsIntoThatFile) {
  const std::string deck = valid_deck_including("cu.toml");
  expect_error({{"deck.toml", deck}, {"cu.toml", "density = 8960\n[eos\n"}}, {"cu.toml", 2, 5, "", ""});
}

TEST(DeckErrors, MissingRequiredKey) {
  expect_deck_error(valid_deck_with(14, ""),
                    {"deck.toml", 11, 1, "body.spacing", "missing required key 'spacing' in [[body]] 'bar'"});
}

TEST(DeckErrors, MissingRunTable) {
  expect_deck_error(valid_deck_with(1, "[output]\n"),
                    {"deck.toml", 1, 1, "run", "missing required table 'run'"});
}

TEST(DeckErrors, WrongType) {
  expect_deck_error(valid_deck_with(2, "end_time = \"soon\""),
                    {"deck.toml", 2, 12, "run.end_time", "expected a number, got a string"});
}

TEST(DeckErrors, WrongTypeForInteger) {
  expect_deck_error(valid_deck_with(2, "end_time = 1e-5\nmax_steps = 2.5"),
                    {"deck.toml", 3, 13, "run.max_steps", "expected an integer, got 2.5"});
}

TEST(DeckErrors, NegativeSpacing) {
  expect_deck_error(valid_deck_with(14, "spacing = -1e-3"),
                    {"deck.toml", 14, 11, "body.spacing", "must be > 0, got -0.001"});
}

TEST(DeckErrors, CflAboveOne) {
  expect_deck_error(valid_deck_with(2, "end_time = 1e-5\ncfl = 1.5"),
                    {"deck.toml", 3, 7, "run.cfl", "must be in (0, 1], got 1.5"});
}

TEST(DeckErrors, NotANumber) {
  expect_deck_error(valid_deck_with(2, "end_time = nan"),
                    {"deck.toml", 2, 12, "run.end_time", "must be a finite number"});
}

TEST(DeckErrors, UnknownMaterialName) {
  expect_deck_error(valid_deck_with(13, "material = \"coper\""),
                    {"deck.toml", 13, 12, "body.material",
                     "no [[material]] named 'coper'; did you mean 'copper'? (declared: copper)"});
}

TEST(DeckErrors, UnknownEnumValueWithHint) {
  expect_deck_error(valid_deck_with(3, "[sph]\nkernel = \"cubic\""),
                    {"deck.toml", 4, 10, "sph.kernel",
                     "unknown value 'cubic'; did you mean 'cubic_spline'? (allowed: cubic_spline, "
                     "wendland_c2, quintic_spline)"});
}

TEST(DeckErrors, SwitchMustBeTrueOrFalse) {
  expect_deck_error(valid_deck_with(3, "[sph]\ngradient_correction = 1"),
                    {"deck.toml", 4, 23, "sph.gradient_correction", "expected true or false, got an integer"});
}

TEST(DeckErrors, UnknownOutputFieldAtItsElement) {
  expect_deck_error(
      valid_deck_with(3, "[output]\nfields = [\"velocity\", \"presure\"]"),
      {"deck.toml", 4, 23, "output.fields", "unknown value 'presure'; did you mean 'pressure'?"});
}

TEST(DeckErrors, MissingIncludeFileListsPathsTried) {
  ParseOptions options;
  options.include_dirs = {"/usr/share/hvi/decks"};
  expect_error({{"deck.toml", valid_deck_including("materials/cu.toml")}},
               {"deck.toml", 6, 11, "material.include",
                "cannot find material file 'materials/cu.toml'; tried: materials/cu.toml, "
                "/usr/share/hvi/decks/materials/cu.toml"},
               options);
}

TEST(DeckErrors, IncludeAndInlineKeysTogether) {
  expect_deck_error(valid_deck_with(6, "include = \"cu.toml\"\ndensity = 8960"),
                    {"deck.toml", 7, 11, "material.density", "not both"});
}

TEST(DeckErrors, DuplicateBodyName) {
  const std::string deck = lines(kValidDeck) + "\n[[body]]\nname = \"bar\"\n";
  expect_deck_error(deck, {"deck.toml", 18, 8, "body.name", "the name 'bar' is already used"});
}

TEST(DeckErrors, DuplicateMaterialName) {
  expect_deck_error(valid_deck_with(10, "[[material]]\nname = \"copper\"\n"),
                    {"deck.toml", 11, 8, "material.name", "already used"});
}

TEST(DeckErrors, BadArrayLength) {
  expect_deck_error(valid_deck_with(15, "shape = { kind = \"sphere\", radius = 0.01 }\nvelocity = [0, -190]"),
                    {"deck.toml", 16, 12, "body.velocity", "expected an array of 3 numbers, got 2 elements"});
}

TEST(DeckErrors, ArrayElementOfWrongType) {
  expect_deck_error(
      valid_deck_with(15, "shape = { kind = \"sphere\", radius = 0.01 }\nvelocity = [0, \"x\", 1]"),
      {"deck.toml", 16, 16, "body.velocity", "expected a number, got a string"});
}

TEST(DeckErrors, SpacingLargerThanShape) {
  expect_deck_error(
      valid_deck_with(14, "spacing = 0.03"),
      {"deck.toml", 14, 11, "body.spacing", "spacing 0.03 is larger than the sphere's diameter (0.02)"});
}

TEST(DeckErrors, TubeWallThinnerThanSpacing) {
  expect_deck_error(
      valid_deck_with(15,
                      "shape = { kind = \"cylinder\", radius = 0.01, length = 0.1, inner_radius = 0.0095 }"),
      {"deck.toml", 14, 11, "body.spacing", "the tube's wall thickness"});
}

TEST(DeckErrors, InnerRadiusNotBelowRadius) {
  expect_deck_error(
      valid_deck_with(15,
                      "shape = { kind = \"cylinder\", radius = 0.01, length = 0.1, inner_radius = 0.01 }"),
      {"deck.toml", 15, 74, "shape.inner_radius", "must be in [0, 0.01)"});
}

TEST(DeckErrors, ZeroAxis) {
  expect_deck_error(
      valid_deck_with(15, "shape = { kind = \"cylinder\", radius = 0.01, length = 0.1, axis = [0, 0, 0] }"),
      {"deck.toml", 15, 66, "shape.axis", "must be a nonzero vector"});
}

TEST(DeckErrors, BoxMaxNotAboveMin) {
  expect_deck_error(valid_deck_with(15, "shape = { kind = \"box\", min = [0, 0, 0], max = [1, 0, 1] }"),
                    {"deck.toml", 15, 48, "shape.max", "y: max 0 <= min 0"});
}

TEST(DeckErrors, RevolvedProfileMustIncrease) {
  expect_deck_error(
      valid_deck_with(15,
                      "shape = { kind = \"revolved\", profile = [[0, 0.01], [0.05, 0.01], [0.04, 0.01]] }"),
      {"deck.toml", 15, 66, "shape.profile", "z must increase strictly"});
}

TEST(DeckErrors, MisspeltShapeKind) {
  expect_deck_error(valid_deck_with(15, "shape = { knd = \"sphere\", radius = 0.01 }"),
                    {"deck.toml", 15, 11, "shape.knd", "did you mean 'kind'?"});
}

TEST(DeckErrors, RegionCannotBeRevolved) {
  const std::string deck =
      lines(kValidDeck) +
      "[[boundary]]\nbody = \"bar\"\nregion = { kind = \"revolved\", profile = [[0, 1], [1, 1]] }\n"
      "fix = [\"x\"]\n";
  expect_deck_error(deck, {"deck.toml", 18, 19, "region.kind", "unknown value 'revolved'"});
}

TEST(DeckErrors, BoundaryOnUnknownBody) {
  const std::string deck = lines(kValidDeck) + "[[boundary]]\nbody = \"barr\"\nfix = [\"x\"]\n";
  expect_deck_error(deck,
                    {"deck.toml", 17, 8, "boundary.body", "no [[body]] named 'barr'; did you mean 'bar'?"});
}

TEST(DeckErrors, BoundaryFixListedTwice) {
  const std::string deck = lines(kValidDeck) + "[[boundary]]\nbody = \"bar\"\nfix = [\"x\", \"z\", \"x\"]\n";
  expect_deck_error(deck, {"deck.toml", 18, 18, "boundary.fix", "'x' is listed twice"});
}

TEST(DeckErrors, SpinCentreWithoutSpin) {
  const std::string deck = lines(kValidDeck) + "[[initial]]\nbody = \"bar\"\ncenter = [0, 0, 0]\n";
  expect_deck_error(deck, {"deck.toml", 18, 10, "initial.center", "give angular_velocity too"});
}

TEST(DeckErrors, InitialSetsNothing) {
  const std::string deck = lines(kValidDeck) + "[[initial]]\nbody = \"bar\"\n";
  expect_deck_error(deck,
                    {"deck.toml", 16, 1, "initial.internal_energy", "give internal_energy, velocity and/or angular_velocity"});
}

TEST(DeckErrors, DetonationOfABodyThatIsNotAnExplosive) {
  const std::string deck = lines(kValidDeck) + "[[detonation]]\nbody = \"bar\"\npoint = [0, 0, 0]\n";
  expect_deck_error(deck, {"deck.toml", 17, 8, "detonation.body", "which is not an explosive"});
}

TEST(DeckErrors, ShearAndYoungsModulusTogether) {
  expect_deck_error(
      valid_deck_with(7, "elastic = { shear_modulus = 46e9, youngs_modulus = 120e9, poisson_ratio = 0.3 }"),
      {"deck.toml", 7, 52, "elastic.youngs_modulus", "give shear_modulus or youngs_modulus + poisson_ratio"});
}

TEST(DeckErrors, PoissonRatioOutOfRange) {
  expect_deck_error(valid_deck_with(7, "elastic = { youngs_modulus = 120e9, poisson_ratio = 0.5 }"),
                    {"deck.toml", 7, 53, "elastic.poisson_ratio", "must be in [0, 0.5)"});
}

TEST(DeckErrors, StrengthNeedsElasticTable) {
  expect_deck_error(valid_deck_with(7, ""),
                    {"deck.toml", 9, 12, "strength.kind", "needs an [elastic] table"});
}

TEST(DeckErrors, LinearEosNeedsBulkModulusWithoutYoungsModulus) {
  expect_deck_error(valid_deck_with(8, "eos = { kind = \"linear\" }"),
                    {"deck.toml", 8, 7, "eos.bulk_modulus", "missing required key 'bulk_modulus'"});
}

TEST(DeckErrors, TangentModulusNotBelowYoungsModulus) {
  expect_deck_error(
      valid_deck_with(
          7, 9,
          "elastic = { youngs_modulus = 1e9, poisson_ratio = 0.3 }\n"
          "eos = { kind = \"linear\" }\n"
          "strength = { kind = \"linear_hardening\", yield_stress = 1e8, tangent_modulus = 2e9 }"),
      {"deck.toml", 9, 79, "strength.tangent_modulus", "must be smaller than youngs_modulus (1e+09)"});
}

TEST(DeckErrors, HRangeMustBracketOne) {
  expect_deck_error(valid_deck_with(3, "[sph]\nh_range = [1.5, 2]"),
                    {"deck.toml", 4, 11, "sph.h_range", "0 < min_ratio <= 1 <= max_ratio"});
}

TEST(DeckErrors, CompatibleEnergyNeedsTheSymmetricForm) {
  expect_deck_error(valid_deck_with(3, "[sph]\nformulation = \"fluid\"\nenergy = \"compatible\""),
                    {"deck.toml", 5, 10, "sph.energy", "needs formulation = \"symmetric\""});
  expect_deck_error(valid_deck_with(3, "[sph]\nenergy = \"exact\""), {"deck.toml", 4, 10, "sph.energy", "compatible"});
}

TEST(DeckErrors, MaterialArrayWrittenAsTable) {
  expect_deck_error(
      "[run]\nend_time = 1\n[material]\nname = \"x\"\n",
      {"deck.toml", 3, 1, "material", "expected an array of tables ([[material]]), got a table"});
}

}  // namespace
}  // namespace hvi::deck
