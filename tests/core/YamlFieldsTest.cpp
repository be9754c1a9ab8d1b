// The YAML field reader on its own: each typed getter accepts its values and rejects the others with a message in
// the one format `file:line: field: problem`, wrong YAML types included.
#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.h"
#include "core/io/YamlFields.h"

using fleet::YamlFields;

namespace
{
    const YamlFields f("f.yaml");

    /** One field per line: n on line 1, i on line 2, ..., z (no value) on line 7. */
    YAML::Node doc()
    {
        return YAML::Load("n: 2.5\ni: 7\nb: yes\ns: word\nl: [1, 2, 3]\nm: {k: 1}\nz:\n");
    }

    template <typename Fn>
    std::string errorOf(Fn fn)
    {
        try
        {
            fn();
        }
        catch (const fleet::InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(YamlFields, GettersReadTheirType)
{
    const YAML::Node d = doc();
    EXPECT_EQ(f.number(d["n"], "n"), 2.5);
    EXPECT_EQ(f.integer(d["i"], "i", 0, 10), 7);
    EXPECT_TRUE(f.boolean(d["b"], "b"));
    EXPECT_EQ(f.string(d["s"], "s"), "word");
    EXPECT_EQ(f.numbers(d["l"], "l", 3), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(f.integers(d["l"], "l", 0), (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(f.choice(d["s"], "s", {"other", "word"}), 1u);
    enum class Colour
    {
        Red,
        Word
    };
    EXPECT_EQ(f.choice<Colour>(d["s"], "s", {{"red", Colour::Red}, {"word", Colour::Word}}), Colour::Word);
    // Optional fields: the fallback when absent.
    EXPECT_EQ(f.number(d, "absent", "absent", 4.0, 0.0, 10.0), 4.0);
    EXPECT_EQ(f.integer(d, "absent", "absent", 3, 0, 10), 3);
    EXPECT_FALSE(f.boolean(d, "absent", "absent", false));
    EXPECT_FALSE(f.child(d, "absent", "absent", false).IsDefined());
    EXPECT_EQ(f.number(d, "n", "n", 4.0, 0.0, 10.0), 2.5);
}

TEST(YamlFields, RangesAndTheirMessages)
{
    const YAML::Node d = doc();
    EXPECT_EQ(errorOf([&] { f.number(d["n"], "n", 0.0, 2.5, false, true); }),
              "f.yaml:1: n: must be in [0, 2.5), got 2.5");
    EXPECT_EQ(errorOf([&] { f.number(d["n"], "n", 2.5, INFINITY, true); }), "f.yaml:1: n: must be > 2.5, got 2.5");
    EXPECT_EQ(errorOf([&] { f.number(d["n"], "n", 3.0); }), "f.yaml:1: n: must be >= 3, got 2.5");
    EXPECT_EQ(errorOf([&] { f.number(d["n"], "n", -INFINITY, 1.0); }), "f.yaml:1: n: must be <= 1, got 2.5");
    EXPECT_EQ(f.number(d["n"], "n", 2.5, 2.5), 2.5);  // closed ends include the bound
    EXPECT_EQ(errorOf([&] { f.integer(d["i"], "i", 0, 5); }), "f.yaml:2: i: must be in [0, 5], got 7");
    EXPECT_EQ(errorOf([&] { f.numbers(d["l"], "l", 3, 1.5); }), "f.yaml:5: l[0]: must be >= 1.5, got 1");
    EXPECT_EQ(errorOf([&] { f.numbers(d["l"], "l", 2); }), "f.yaml:5: l: expected a list of 2 numbers, got 3");
    EXPECT_EQ(errorOf([&] { f.number(YAML::Load("x: .inf")["x"], "x"); }),
              "f.yaml:1: x: expected a finite number, got '.inf'");
}

TEST(YamlFields, WrongTypesAreInputErrors)
{
    const YAML::Node d = doc();
    EXPECT_EQ(errorOf([&] { f.number(d["l"], "l"); }), "f.yaml:5: l: expected a number, got a list");
    EXPECT_EQ(errorOf([&] { f.number(d["s"], "s"); }), "f.yaml:4: s: expected a number, got 'word'");
    EXPECT_EQ(errorOf([&] { f.integer(d["n"], "n"); }), "f.yaml:1: n: expected an integer, got '2.5'");
    EXPECT_EQ(errorOf([&] { f.boolean(d["s"], "s"); }), "f.yaml:4: s: expected true or false, got 'word'");
    EXPECT_EQ(errorOf([&] { f.string(d["m"], "m"); }), "f.yaml:6: m: expected a string, got a mapping");
    EXPECT_EQ(errorOf([&] { f.choice(d["l"], "l", {"a", "b"}); }), "f.yaml:5: l: expected one of a, b, got a list");
    EXPECT_EQ(errorOf([&] { f.choice(d["s"], "s", {"a", "b"}); }), "f.yaml:4: s: expected one of a, b, got 'word'");
    EXPECT_EQ(errorOf([&] { f.numbers(d["m"], "m", 0); }), "f.yaml:6: m: expected a list of numbers, got a mapping");
    EXPECT_EQ(errorOf([&] { f.integers(d["s"], "s", 2); }), "f.yaml:4: s: expected a list of 2 integers, got 'word'");
    EXPECT_EQ(errorOf([&] { f.list(d["m"], "m"); }), "f.yaml:6: m: expected a list, got a mapping");
    EXPECT_EQ(errorOf([&] { f.list(YAML::Load("x: []")["x"], "x", true); }),
              "f.yaml:1: x: expected a non-empty list, got an empty list");
    EXPECT_EQ(errorOf([&] { f.child(d["s"], "k", "s.k", false); }), "f.yaml:4: s: expected a mapping, got 'word'");
    EXPECT_EQ(errorOf([&] { f.onlyKeys(d["l"], "l", {"k"}); }), "f.yaml:5: l: expected a mapping, got a list");
}

TEST(YamlFields, MissingEmptyAndUnknownFields)
{
    const YAML::Node d = doc();
    EXPECT_EQ(errorOf([&] { f.child(d["m"], "q", "m.q", true); }), "f.yaml:6: m.q: missing required field");
    // "z:" with no value: located at the key, not at the line yaml-cpp gives the empty value.
    EXPECT_EQ(errorOf([&] { f.child(d, "z", "z", false); }), "f.yaml:7: z: expected a value, got nothing");
    EXPECT_EQ(errorOf([&] { f.onlyKeys(d["m"], "m", {"j"}); }), "f.yaml:6: m.k: unknown field (known: j)");
    EXPECT_EQ(errorOf([&] { f.onlyKeys(d, "", {"n"}); }), "f.yaml:2: i: unknown field (known: n)");
    EXPECT_EQ(errorOf([&] { f.fail(d, "", "whole-file problem"); }), "f.yaml:1: whole-file problem");
    EXPECT_EQ(f.where(YAML::Node(YAML::NodeType::Undefined), "a.b"), "f.yaml: a.b");
    EXPECT_EQ(YamlFields::join("", "k"), "k");
    EXPECT_EQ(YamlFields::join("a.b", "k"), "a.b.k");
    EXPECT_EQ(YamlFields::index("a", 3), "a[3]");
    EXPECT_EQ(errorOf([] { fleet::loadYaml("a: [1", "t.yaml", true); }).rfind("t.yaml:", 0), 0u);
    EXPECT_EQ(errorOf([] { fleet::loadYaml("/nonexistent/x.yaml", "/nonexistent/x.yaml"); }),
              "/nonexistent/x.yaml: cannot open file: No such file or directory");
}
