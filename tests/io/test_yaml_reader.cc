// The strict YAML reader every file kind uses: typed values, enum names, list elements, and
// messages naming the file and the key path.
#include <gtest/gtest.h>

#include "foresight/io/yaml_archive.h"
#include "foresight/io/yaml_reader.h"
#include "test_paths.h"

namespace foresight {

enum class Colour { kRed, kGreen };
inline constexpr EnumNameTable<Colour, 2> kColourNames = {{{Colour::kRed, "red"}, {Colour::kGreen, "green"}}};

struct Inner {
  double length_m = 1.0;
  Colour colour = Colour::kRed;
};
struct Outer {
  int count = 3;
  Vec3d offset_m = Vec3d(1, 2, 3);
  Inner inner;
};

template <typename A>
void visitFields(A& a, Inner& i) {
  a("length_m", &i.length_m);
  a("colour", &i.colour, kColourNames);
}
template <typename A>
void visitFields(A& a, Outer& o) {
  a("count", &o.count);
  a("offset_m", &o.offset_m);
  a.section("inner", &o.inner);
}

namespace {

using io::YamlReader;

Outer parse(const std::string& text) {
  Outer o;
  io::readFields(YamlReader(io::parseYaml(text, "f.yaml"), "f.yaml", ""), &o);
  return o;
}

std::string errorOf(const std::string& text) {
  return test::invalidArgumentMessage([&] { parse(text); });
}

TEST(YamlReader, TheFieldListReadsWhatItWritesAndKeepsAbsentKeys) {
  const Outer d = parse("inner:\n  colour: green\n");
  EXPECT_EQ(d.count, 3);
  EXPECT_EQ(d.inner.colour, Colour::kGreen);
  Outer o;
  o.count = 7;
  o.offset_m = Vec3d(0.1, -2.5, 1e-9);
  o.inner.length_m = 1.0 / 3.0;
  const Outer back = parse(io::writeFields(o));
  EXPECT_EQ(back.count, 7);
  EXPECT_EQ(back.offset_m, o.offset_m);
  EXPECT_EQ(back.inner.length_m, o.inner.length_m);  // 17 digits: bit-exact
  EXPECT_EQ(io::writeFields(back), io::writeFields(o));
}

TEST(YamlReader, ErrorsNameTheFileTheKeyPathAndWhatIsAllowed) {
  EXPECT_EQ(errorOf("inner:\n  colour: blue\n"),
            "f.yaml: inner.colour: got 'blue', allowed: red, green");
  EXPECT_EQ(errorOf("inner:\n  lenght_m: 2\n"),
            "f.yaml: inner.lenght_m: unknown key; allowed here: length_m, colour");
  EXPECT_EQ(errorOf("count: 2.5\n"), "f.yaml: count: expected an integer, got '2.5'");
  EXPECT_EQ(errorOf("offset_m: [1, 2]\n"), "f.yaml: offset_m: expected a list of 3 numbers, got a list");
  EXPECT_EQ(errorOf("inner: 4\n"), "f.yaml: inner: expected a mapping of keys to values");
  EXPECT_NE(errorOf("count: [").find("f.yaml: not valid YAML"), std::string::npos);
}

TEST(YamlReader, AKeyWrittenTwiceIsAnErrorNamingItsPathAndLines) {
  // yaml-cpp answers a lookup with the first of two equal keys: the second section was ignored.
  EXPECT_EQ(test::invalidArgumentMessage([] { io::parseYaml("count: 1\ncount: 2\n", "d.yaml"); }),
            "d.yaml: count: key written twice (lines 1 and 2)");
  EXPECT_EQ(test::invalidArgumentMessage(
                [] { io::parseYaml("inner:\n  colour: red\n  length_m: 2\n  colour: green\n", "d.yaml"); }),
            "d.yaml: inner.colour: key written twice (lines 2 and 4)");
  EXPECT_EQ(test::invalidArgumentMessage(
                [] { io::parseYaml("items:\n  - {a: 1}\n  - {a: 1, a: 2}\n", "d.yaml"); }),
            "d.yaml: items[1].a: key written twice (lines 3 and 3)");
  // A mapping used as a key (the fuzzer's find: yaml-cpp's bare "bad conversion" before).
  EXPECT_EQ(test::invalidArgumentMessage(
                [] { io::parseYaml("scenes:\n  - {preset: apartment, seed: 1}: 20\n", "d.yaml"); }),
            "d.yaml: scenes[0]: a key that is a mapping or a list (line 2); keys are plain names");
  EXPECT_NE(test::invalidArgumentMessage([] { io::parseYaml("[a, b]: 1\n", "d.yaml"); })
                .find("d.yaml: top level: a key that is a mapping or a list (line 1)"),
            std::string::npos);
  // Equal keys in different mappings, and aliases, are fine.
  EXPECT_NO_THROW(io::parseYaml("x: &v {a: 1}\ny: *v\nz: {a: 2}\n", "d.yaml"));
  // Nested aliases that would expand to 10^9 nodes are refused, not walked.
  std::string laughs = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 9; ++k) {
    const std::string prev = "*a" + std::to_string(k - 1);
    laughs += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + prev;
    for (int j = 1; j < 10; ++j) laughs += ", " + prev;
    laughs += "]\n";
  }
  EXPECT_NE(test::invalidArgumentMessage([&] { io::parseYaml(laughs, "l.yaml"); }).find("l.yaml: more than"),
            std::string::npos);
}

TEST(YamlReader, ListElementsAreNamedByIndex) {
  YamlReader r(io::parseYaml("items: [{a: 1}, {a: x}]\nnames: [p, [q]]\n", "l.yaml"), "l.yaml", "");
  ASSERT_EQ(r.listSize("items", true), 2u);
  int a = 0;
  YamlReader first = r.element("items", 0);
  first.read("a", &a);
  EXPECT_EQ(a, 1);
  YamlReader second = r.element("items", 1);
  EXPECT_EQ(test::invalidArgumentMessage([&] { second.read("a", &a); }),
            "l.yaml: items[1].a: expected an integer, got 'x'");
  std::string name;
  r.readElement("names", 0, &name);
  EXPECT_EQ(name, "p");
  EXPECT_EQ(test::invalidArgumentMessage([&] { r.readElement("names", 1, &name); }),
            "l.yaml: names[1]: expected a string, got a list");
  EXPECT_EQ(test::invalidArgumentMessage([&] { r.listSize("missing", true); }),
            "l.yaml: missing: expected a non-empty list");
  EXPECT_EQ(r.listSize("missing", false), 0u);
  r.finish();  // every key was read
}

}  // namespace
}  // namespace foresight
