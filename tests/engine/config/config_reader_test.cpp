// Strict YAML reading into typed configs: types, defaults, unknown keys with suggestions,
// includes, --set overrides, marks in messages, and reader -> writer -> reader round trips.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "engine/components/register_engine.hpp"
#include "engine/config/config_loader.hpp"
#include "engine/config/config_node.hpp"
#include "engine/config/registry.hpp"
#include "engine/config/task_config.hpp"
#include "tasks/examples/register_examples.hpp"
#include "tests/support/task_fixture.hpp"
#include "tests/support/test_files.hpp"

using namespace dynopt;
using dynopt::testing::TempDir;
namespace fs = std::filesystem;

namespace {

enum class Colour { Red, Green };
}  // namespace

template <>
struct dynopt::EnumNames<Colour> {
  static constexpr std::array<std::pair<Colour, std::string_view>, 2> names{
      {{Colour::Red, "red"}, {Colour::Green, "green"}}};
};

namespace {

struct Inner {
  double stiffness = 1e6;
  template <class V>
  void visit(V& v) {
    v("stiffness", stiffness, "N/m", "contact stiffness", {.min = 0.0, .min_exclusive = true});
  }
  bool operator==(const Inner&) const = default;
};

struct Sample {
  bool flag = false;
  int count = 3;
  double gain = 0.5;
  std::string label = "abc";
  Colour colour = Colour::Red;
  Interval range{-1.0, 1.0};
  std::optional<double> maybe;
  std::vector<double> values{1.0, 2.0};
  NamedList<Interval> bounds;
  Inner inner;
  std::vector<Inner> inners;
  template <class V>
  void visit(V& v) {
    v("flag", flag, "-", "a flag");
    v("count", count, "-", "a count", {.min = 1, .max = 10});
    v("gain", gain, "-", "a gain");
    v("label", label, "-", "a label");
    v("colour", colour, "-", "a colour");
    v("range", range, "m", "a range");
    v("maybe", maybe, "s", "optional");
    v("values", values, "-", "numbers");
    v("bounds", bounds, "SI", "glob -> bounds");
    v("inner", inner, "-", "nested");
    v("inners", inners, "-", "nested list");
  }
  void validate(const ConfigChecker& c) const {
    if (gain > 100.0 && count > 5) c.fail("gain", "too large together with count > 5");
  }
  bool operator==(const Sample&) const = default;
};

Sample readSample(const std::string& text, const std::string& file = "s.yaml") {
  const ConfigNode n = parseYaml(text, file);
  ReadContext ctx;
  return readConfig<Sample>(n.isNull() ? ConfigNode::makeMap() : n, ctx);
}

/// Message of the ConfigError thrown by f ("" when nothing is thrown).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("WRONG EXCEPTION TYPE: ") + e.what();
  }
  return "";
}

class Registries : public ::testing::Test {
 protected:
  void SetUp() override {
    registerEngine(reg);
    tasks::registerExamples(reg);
  }
  RegistrySet reg;
};

const std::string kTask =
    dynopt::testing::doubleIntegratorTask("transcription: { type: trapezoidal, intervals: 20 }\n");

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST(ConfigNode, MarksAreOneBasedAndNameTheFile) {
  const ConfigNode n = parseYaml("a:\n  b: 12\n  c: [1, 2]\n", "f.yaml");
  const ConfigNode* b = n.find("a")->find("b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->mark().file, "f.yaml");
  EXPECT_EQ(b->mark().line, 2);
  EXPECT_EQ(b->mark().column, 6);
  EXPECT_EQ(n.find("a")->findEntry("c")->key_mark.line, 3);
  EXPECT_EQ(n.find("a")->findEntry("c")->key_mark.column, 3);
}

TEST(ConfigNode, DuplicateKeysAndSyntaxErrorsAreLocated) {
  EXPECT_EQ(errorOf([] { parseYaml("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3:1: a: duplicate key (first given at line 1)");
  const std::string e = errorOf([] { parseYaml("a: [1, 2\nb: 3\n", "s.yaml"); });
  EXPECT_TRUE(std::regex_search(e, std::regex("^s\\.yaml:[0-9]+:[0-9]+: YAML syntax error"))) << e;
}

TEST(ConfigNode, EmitterRoundTripsAwkwardStrings) {
  ConfigNode m = ConfigNode::makeMap();
  m.set("v/*", stringNode("*"));
  m.set("q", stringNode("say \"hi\"\n\tnow: yes # not a comment"));
  m.set("empty", stringNode(""));
  ConfigNode s = ConfigNode::makeSequence();
  s.push(numberNode(-kInf));
  s.push(numberNode(0.1));
  m.set("list", s);
  const std::string text = emitYaml(m);
  const ConfigNode back = parseYaml(text, "x");
  EXPECT_TRUE(back.sameAs(m)) << text;
}

TEST(ConfigReader, DefaultsWhenKeysAreAbsent) {
  const Sample s = readSample("{}");
  EXPECT_EQ(s, Sample{});
}

TEST(ConfigReader, ReadsEveryFieldType) {
  const Sample s = readSample(R"(
flag: yes
count: 7
gain: -2.5e-3
label: "hello world"
colour: green
range: [-.inf, 3]
maybe: 0.25
values: [1, 2, 3.5]
bounds: { "v/*": [-20, 20], u: 1.5 }
inner: { stiffness: 2.0e5 }
inners: [ { stiffness: 1 }, {} ]
)");
  EXPECT_TRUE(s.flag);
  EXPECT_EQ(s.count, 7);
  EXPECT_DOUBLE_EQ(s.gain, -2.5e-3);
  EXPECT_EQ(s.label, "hello world");
  EXPECT_EQ(s.colour, Colour::Green);
  EXPECT_EQ(s.range.lower, -kInf);
  EXPECT_EQ(s.range.upper, 3.0);
  ASSERT_TRUE(s.maybe.has_value());
  EXPECT_EQ(*s.maybe, 0.25);
  EXPECT_EQ(s.values, (std::vector<double>{1, 2, 3.5}));
  ASSERT_EQ(s.bounds.items.size(), 2u);
  EXPECT_EQ(s.bounds.items[0].first, "v/*");
  EXPECT_EQ(s.bounds.items[0].second, (Interval{-20, 20}));
  EXPECT_EQ(s.bounds.items[1].second, Interval::fixed(1.5));
  EXPECT_EQ(s.inner.stiffness, 2e5);
  ASSERT_EQ(s.inners.size(), 2u);
  EXPECT_EQ(s.inners[0].stiffness, 1.0);
  EXPECT_EQ(s.inners[1].stiffness, 1e6);
}

TEST(ConfigReader, UnknownKeySuggestsTheClosest) {
  EXPECT_EQ(errorOf([] { readSample("inner: { stifness: 3 }\n"); }),
            "s.yaml:1:10: inner.stifness: unknown key 'stifness' (did you mean 'stiffness'?); "
            "valid keys here: stiffness");
  const std::string e = errorOf([] { readSample("count: 2\ncolor: red\n"); });
  EXPECT_NE(e.find("s.yaml:2:1: color: unknown key 'color' (did you mean 'colour'?)"),
            std::string::npos)
      << e;
}

TEST(ConfigReader, WrongTypesAreRejectedWithTheirMark) {
  EXPECT_EQ(errorOf([] { readSample("count: 1.5\n"); }),
            "s.yaml:1:8: count: expected an integer, got '1.5'");
  EXPECT_EQ(errorOf([] { readSample("gain: \"1\"\n"); }),
            "s.yaml:1:7: gain: expected a number, got the text \"1\"");
  EXPECT_EQ(errorOf([] { readSample("flag: 1\n"); }),
            "s.yaml:1:7: flag: expected true or false, got '1'");
  EXPECT_EQ(errorOf([] { readSample("values: 3\n"); }),
            "s.yaml:1:9: values: expected a list [...], got '3'");
  EXPECT_EQ(errorOf([] { readSample("inner: 3\n"); }),
            "s.yaml:1:8: inner: expected a map of keys, got '3'");
  EXPECT_EQ(errorOf([] { readSample("label: [1]\n"); }),
            "s.yaml:1:8: label: expected a text value, got a list");
  EXPECT_EQ(errorOf([] { readSample("colour: gren\n"); }),
            "s.yaml:1:9: colour: unknown value 'gren' (did you mean 'green'?); expected one of: "
            "red, green");
  EXPECT_EQ(errorOf([] { readSample("gain: .nan\n"); }),
            "s.yaml:1:7: gain: NaN is not allowed here");
  EXPECT_EQ(errorOf([] { readSample("values: [1, x]\n"); }),
            "s.yaml:1:13: values[1]: expected a number, got 'x'");
  EXPECT_EQ(errorOf([] { readSample("gain:\n"); }),
            "s.yaml:1:1: gain: expected a number, got nothing (null)");
}

TEST(ConfigReader, RangesAndConsistency) {
  EXPECT_EQ(errorOf([] { readSample("count: 0\n"); }), "s.yaml:1:8: count: must be >= 1, got 0");
  EXPECT_EQ(errorOf([] { readSample("count: 11\n"); }), "s.yaml:1:8: count: must be <= 10, got 11");
  EXPECT_EQ(errorOf([] { readSample("inner: { stiffness: 0 }\n"); }),
            "s.yaml:1:21: inner.stiffness: must be > 0, got 0");
  EXPECT_EQ(errorOf([] { readSample("range: [2, 1]\n"); }),
            "s.yaml:1:8: range: empty interval [2, 1]: lower bound exceeds upper bound");
  EXPECT_EQ(errorOf([] { readSample("count: 6\ngain: 101\n"); }),
            "s.yaml:2:1: gain: too large together with count > 5");
  EXPECT_EQ(errorOf([] { readSample("count: 1e3\n"); }),
            "s.yaml:1:8: count: must be <= 10, got 1000");
}

TEST(ConfigReader, SchemaDocumentsEveryField) {
  const SchemaRows rows = schemaOf<Sample>();
  ASSERT_GE(rows.size(), 11u);
  EXPECT_EQ(rows[1].key, "count");
  EXPECT_EQ(rows[1].type, "integer");
  EXPECT_EQ(rows[1].default_text, "3");
  EXPECT_EQ(rows[1].checks, ">= 1, <= 10");
  EXPECT_EQ(rows[4].type, "red|green");
  // nested struct rows follow their parent, one level deeper
  const auto it = std::find_if(rows.begin(), rows.end(),
                               [](const SchemaRow& r) { return r.key == "stiffness"; });
  ASSERT_NE(it, rows.end());
  EXPECT_EQ(it->depth, 1);
  EXPECT_EQ(it->unit, "N/m");
}

// ---------------------------------------------------------------------------------------------

TEST(ConfigLoader, IncludesMergeInOrderAndOwnKeysWin) {
  TempDir d;
  d.write("frag/a.yaml", "gain: 1.0\ninner: { stiffness: 5 }\nvalues: [9]\nlabel: from_a\n");
  d.write("frag/b.yaml", "include: a.yaml\nlabel: from_b\ncount: 4\n");  // relative to frag/
  const fs::path main = d.write("main.yaml", "include: [frag/b.yaml]\ncount: 2\nvalues: [1, 2]\n");
  const ConfigNode root = loadConfigFile(main);
  ReadContext ctx;
  const Sample s = readConfig<Sample>(root, ctx);
  EXPECT_EQ(s.gain, 1.0);                            // from a
  EXPECT_EQ(s.inner.stiffness, 5);                   // from a
  EXPECT_EQ(s.label, "from_b");                      // b overrides a
  EXPECT_EQ(s.count, 2);                             // main overrides b
  EXPECT_EQ(s.values, (std::vector<double>{1, 2}));  // lists are replaced whole
}

TEST(ConfigLoader, ErrorsInFragmentsNameTheFragment) {
  TempDir d;
  d.write("frag.yaml", "count: 3\n\ninner: { stifnes: 2 }\n");
  const fs::path main = d.write("main.yaml", "include: frag.yaml\n");
  const std::string e = errorOf([&] {
    ReadContext ctx;
    readConfig<Sample>(loadConfigFile(main), ctx);
  });
  EXPECT_NE(e.find("frag.yaml:3:10: inner.stifnes: unknown key"), std::string::npos) << e;
}

TEST(ConfigLoader, MissingIncludesAndCyclesAreErrors) {
  TempDir d;
  const fs::path m1 = d.write("m1.yaml", "count: 1\ninclude: nope.yaml\n");
  std::string e = errorOf([&] { loadConfigFile(m1); });
  EXPECT_NE(e.find("m1.yaml:2:10: include: cannot open"), std::string::npos) << e;
  d.write("x.yaml", "include: y.yaml\n");
  d.write("y.yaml", "gain: 2\ninclude: x.yaml\n");
  const fs::path m2 = d.write("m2.yaml", "include: x.yaml\n");
  e = errorOf([&] { loadConfigFile(m2); });
  EXPECT_NE(e.find("y.yaml:2:10: include: include cycle: x.yaml -> y.yaml -> x.yaml"),
            std::string::npos)
      << e;
  const fs::path m3 = d.write("m3.yaml", "include: self.yaml\n");
  d.write("self.yaml", "include: self.yaml\n");
  EXPECT_NE(errorOf([&] { loadConfigFile(m3); }).find("include cycle"), std::string::npos);
  const fs::path m4 = d.write("m4.yaml", "include: list.yaml\n");
  d.write("list.yaml", "- 1\n");
  EXPECT_NE(errorOf([&] {
              loadConfigFile(m4);
            }).find("list.yaml:1:1: an included fragment must be a map"),
            std::string::npos);
}

TEST(ConfigLoader, IncludeOfADeviceOrPipeIsAnErrorNotAHang) {
  TempDir d;
  const fs::path m = d.write("m.yaml", "count: 1\ninclude: /dev/zero\n");
  EXPECT_NE(errorOf([&] { loadConfigFile(m); }).find("m.yaml:2:10: include: '/dev/zero' is not "
                                                      "a regular file"),
            std::string::npos);
  const fs::path fifo = d.path / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const fs::path m2 = d.write("m2.yaml", "include: fifo.yaml\n");
  EXPECT_NE(errorOf([&] { loadConfigFile(m2); }).find("is not a regular file"), std::string::npos);
}

TEST(ConfigLoader, OverridesReplaceAddAndIndex) {
  ConfigNode root = parseYaml("count: 2\ninners: [ {stiffness: 1}, {stiffness: 2} ]\n", "o.yaml");
  applyOverride(root, "count=5", 1);
  applyOverride(root, "inner.stiffness=7", 2);  // creates the missing map
  applyOverride(root, "inners[1].stiffness=9", 3);
  applyOverride(root, "bounds[\"v/*\"]=[0, 1]", 4);
  applyOverride(root, "values=[4, 5, 6]", 5);
  ReadContext ctx;
  const Sample s = readConfig<Sample>(root, ctx);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.inner.stiffness, 7);
  EXPECT_EQ(s.inners[1].stiffness, 9);
  ASSERT_EQ(s.bounds.items.size(), 1u);
  EXPECT_EQ(s.bounds.items[0].first, "v/*");
  EXPECT_EQ(s.values, (std::vector<double>{4, 5, 6}));
}

TEST(ConfigLoader, BadOverridesAreLocatedOnTheCommandLine) {
  ConfigNode root = parseYaml("count: 2\n", "o.yaml");
  EXPECT_EQ(errorOf([&] {
              ConfigNode r = root;
              applyOverride(r, "cuont=3", 1);
              ReadContext ctx;
              readConfig<Sample>(r, ctx);
            }),
            "--set[1]:1:1: cuont: unknown key 'cuont' (did you mean 'count'?); valid keys here: "
            "flag, count, gain, label, colour, range, maybe, values, bounds, inner, inners");
  EXPECT_EQ(errorOf([&] {
              ConfigNode r = root;
              applyOverride(r, "gain=abc", 2);
              ReadContext ctx;
              readConfig<Sample>(r, ctx);
            }),
            "--set[2]:1:6: gain: expected a number, got 'abc'");
  EXPECT_NE(errorOf([&] {
              ConfigNode r = root;
              applyOverride(r, "count.x=1", 1);
            }).find("--set[1]:1:1: count.x: 'count' is a value, not a map with keys"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              ConfigNode r = root;
              applyOverride(r, "novalue", 1);
            }).find("expected KEY.PATH=VALUE"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              ConfigNode r = root;
              applyOverride(r, "a..b=1", 1);
            }).find("malformed key path"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              ConfigNode r = root;
              applyOverride(r, "gain=[1, 2", 1);
            }).find("--set[1]:1:"),
            std::string::npos);
}

TEST(ConfigLoader, SplitKeyPath) {
  const auto s = splitKeyPath("problem.costs[2].weight", {});
  EXPECT_EQ(s, (std::vector<std::string>{"problem", "costs", "[2]", "weight"}));
  const auto q = splitKeyPath("problem.bounds[\"v/*\"]", {});
  EXPECT_EQ(q, (std::vector<std::string>{"problem", "bounds", "v/*"}));
}

TEST(ConfigReader, FilePathsResolveAgainstTheirFile) {
  TempDir d;
  const fs::path main = d.write("sub/task.yaml", "problem: { guess: { file: ../data/g.sto } }\n");
  const ConfigNode root = loadConfigFile(main);
  ReadContext ctx;
  ProblemConfig p;
  readStruct(*root.find("problem"), p, "problem", ctx);
  EXPECT_EQ(p.guess.file.path,
            (fs::absolute(d.path) / "data" / "g.sto").lexically_normal().string());
}

// ---------------------------------------------------------------------------------------------

TEST_F(Registries, ListsTypesAndResolvesAliases) {
  const auto& t = reg.get<TranscriptionPtr, TranscriptionContext>();
  EXPECT_EQ(t.types(), (std::vector<std::string>{"trapezoidal", "hermite_simpson",
                                                 "single_shooting", "multiple_shooting"}));
  EXPECT_EQ(t.canonical("hs"), "hermite_simpson");
  EXPECT_EQ(t.canonical("nope"), "");
  const std::vector<std::string> plants{"double_integrator", "brachistochrone", "goddard"};
  EXPECT_EQ((reg.get<PlantPtr, PlantContext>().types()), plants);
  EXPECT_THROW(tasks::registerExamples(reg), InternalError);  // registering twice is a bug
}

TEST_F(Registries, EveryRegisteredFieldHasUnitAndMeaning) {
  for (const RegistryBase* r : reg.all())
    for (const auto& type : r->types()) {
      EXPECT_FALSE(r->summary(type).empty()) << type;
      for (const SchemaRow& row : r->schema(type, &reg)) {
        EXPECT_FALSE(row.doc.empty()) << r->kind() << " " << type << "." << row.key;
        EXPECT_FALSE(row.unit.empty()) << r->kind() << " " << type << "." << row.key;
      }
    }
  for (const SchemaRow& row : taskSchema(reg)) {
    EXPECT_FALSE(row.doc.empty()) << row.key;
    if (row.key != "type") {
      EXPECT_FALSE(row.unit.empty()) << row.key;
    }
  }
}

TEST_F(Registries, TaskDefaultsAndComponentTypes) {
  const LoadedTask t = readTask(parseYaml(kTask, "t.yaml"), reg, "t.yaml");
  EXPECT_EQ(t.config.name, "di");
  EXPECT_EQ(t.config.plant.type, "double_integrator");
  EXPECT_EQ(t.config.plant.as<tasks::DoubleIntegratorConfig>().control_bound, 50.0);
  EXPECT_EQ(t.config.transcription.type, "trapezoidal");
  EXPECT_EQ(t.config.solver.type, "ipopt");  // default component
  EXPECT_EQ(t.config.output.dir, "results/di");
  ASSERT_EQ(t.config.problem.costs.size(), 1u);
  EXPECT_EQ(t.config.problem.costs[0].type, "control_effort");
  EXPECT_EQ(t.marks.key("problem.costs[0].weight").line, 8);
}

TEST_F(Registries, UnknownTypesListTheRegisteredOnes) {
  std::string text = kTask;
  text.replace(text.find("trapezoidal"), 11, "trapezodial");
  const std::string e = errorOf([&] { readTask(parseYaml(text, "t.yaml"), reg, "t.yaml"); });
  EXPECT_EQ(e,
            "t.yaml:9:24: transcription.type: unknown transcription type 'trapezodial' (did you "
            "mean 'trapezoidal'?); registered transcription types: trapezoidal, hermite_simpson, "
            "single_shooting, multiple_shooting");
  const std::string e2 = errorOf(
      [&] { readTask(parseYaml("plant: { control_bound: 3 }\n", "t.yaml"), reg, "t.yaml"); });
  EXPECT_NE(e2.find("t.yaml:1:8: plant.type: missing key 'type' (registered plant types: "
                    "double_integrator, brachistochrone, goddard)"),
            std::string::npos)
      << e2;
}

TEST_F(Registries, ComponentFieldsAreStrict) {
  std::string text = kTask;
  text.replace(text.find("weight: 1.0"), 11, "wieght: 1.0");
  EXPECT_EQ(errorOf([&] { readTask(parseYaml(text, "t.yaml"), reg, "t.yaml"); }),
            "t.yaml:8:31: problem.costs[0].wieght: unknown key 'wieght' (did you mean "
            "'weight'?); valid keys here: name, weight, normalise, displacement, controls, "
            "exponent, smoothing, type");
}

TEST_F(Registries, RoundTripOfEveryExample) {
  const fs::path dir = fs::path(DYNOPT_SOURCE_DIR) / "configs" / "examples";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    const LoadedTask a = loadTask(e.path(), {"solver.ipopt.print_user_options=yes"}, reg);
    const std::string ya = resolvedYaml(a.config);
    const LoadedTask b = readTask(parseYaml(ya, "resolved.yaml"), reg, "resolved.yaml");
    EXPECT_TRUE(a.config == b.config) << e.path() << "\n" << ya;
    EXPECT_EQ(ya, resolvedYaml(b.config)) << e.path();
    // and the comparison is not vacuous
    LoadedTask c = b;
    c.config.problem.time.initial += 1e-15;
    EXPECT_FALSE(a.config == c.config);
  }
  EXPECT_GE(n, 5);
}

TEST_F(Registries, ResolvedConfigKeepsFullPrecision) {
  const LoadedTask a =
      readTask(parseYaml(std::string(kTask) + "output: { dir: out }\n", "t.yaml"), reg, "t.yaml");
  LoadedTask b = a;
  b.config.problem.time.final = Interval::fixed(0.1 + 0.2);  // 0.30000000000000004
  const LoadedTask c = readTask(parseYaml(resolvedYaml(b.config), "r.yaml"), reg, "r.yaml");
  EXPECT_EQ(c.config.problem.time.final.lower, 0.1 + 0.2);
}
