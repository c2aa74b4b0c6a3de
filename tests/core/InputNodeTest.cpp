#include "blast/io/InputNode.h"

#include "blast/core/Error.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

using blast::InputError;
using blast::Range;
using blast::io::InputNode;

namespace {
std::string messageOf(const std::function<void()> &action) {
  try {
    action();
  } catch (const InputError &e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST_CASE("InputNode reads checked values with defaults", "[io][input]") {
  const auto root = InputNode::fromString("a: 2.5\nb: {c: 3}\nlist: [{x: 1}, {x: 2}]\n", "m.yaml");
  CHECK(root.number("a", Range::positive(), "m") == 2.5);
  CHECK(root.number("missing", 7.0, Range::any(), "m") == 7.0);
  CHECK(root.child("b").integer("c", Range::atLeast(0)) == 3);
  const auto items = root.list("list");
  REQUIRE(items.size() == 2);
  CHECK(items[1].number("x", Range::any(), "1") == 2.0);
  // items[0].x has not been read yet: it counts as unknown until someone asks for it.
  CHECK_THROWS_AS(root.checkUnknownKeys(), InputError);
  CHECK(items[0].number("x", Range::any(), "1") == 1.0);
  CHECK_NOTHROW(root.checkUnknownKeys());
}

TEST_CASE("InputNode names file, line, key and range on bad input", "[io][input]") {
  const auto root = InputNode::fromString("volume: -1\nname: x\nchild:\n  speed: fast\n", "model.yaml");
  const auto out = messageOf([&] { (void)root.number("volume", Range::positive(), "m^3"); });
  CHECK(out.find("model.yaml:1") != std::string::npos);
  CHECK(out.find("volume") != std::string::npos);
  CHECK(out.find("(0, inf)") != std::string::npos);
  CHECK(out.find("m^3") != std::string::npos);

  const auto notNumber = messageOf([&] { (void)root.child("child").number("speed", Range::any(), "m/s"); });
  CHECK(notNumber.find("model.yaml:4: key 'child.speed'") != std::string::npos);

  const auto missing = messageOf([&] { (void)root.number("mass", Range::positive(), "kg"); });
  CHECK(missing.find("required key is missing") != std::string::npos);

  const auto choice = messageOf([&] { (void)root.choice("name", {"a", "b"}); });
  CHECK(choice.find("choose one of: a, b") != std::string::npos);
}

TEST_CASE("InputNode reports the first unknown key with the allowed ones", "[io][input]") {
  const auto root = InputNode::fromString("known: 1\nsub:\n  good: 2\n  typo: 3\n", "f.yaml");
  (void)root.number("known", Range::any(), "1");
  (void)root.child("sub").number("good", Range::any(), "1");
  const auto out = messageOf([&] { root.checkUnknownKeys(); });
  CHECK(out.find("f.yaml:4: key 'sub.typo'") != std::string::npos);
  CHECK(out.find("allowed here: good") != std::string::npos);
}

TEST_CASE("InputNode turns YAML syntax errors into located input errors", "[io][input]") {
  const auto out = messageOf([] { (void)InputNode::fromString("a: [1, 2\nb: 3\n", "bad.yaml"); });
  CHECK(out.find("bad.yaml:") != std::string::npos);
  CHECK(out.find("YAML syntax error") != std::string::npos);
  CHECK_THROWS_AS(InputNode::loadFile("/nonexistent/model.yaml"), InputError);
}

TEST_CASE("Overrides address map keys, named list entries and indices", "[io][input]") {
  const auto path = std::filesystem::temp_directory_path() / "blast_override_test.yaml";
  {
    std::ofstream out(path);
    out << "eos: {gamma: 1.2}\nconduits:\n  - name: muzzle\n    friction: 0.0\ncharges:\n  - mass: 1.0\n";
  }
  const auto root = InputNode::loadFile(
      path.string(), {"eos.gamma=1.3", "conduits.muzzle.friction=0.02", "charges.0.mass=0.5"});
  CHECK(root.child("eos").number("gamma", Range::any(), "1") == 1.3);
  CHECK(root.list("conduits")[0].number("friction", Range::any(), "1") == 0.02);
  CHECK(root.list("charges")[0].number("mass", Range::any(), "kg") == 0.5);
  // A key nobody reads is refused where the readers' keys are checked, naming the --set.
  const auto misspelt = InputNode::loadFile(path.string(), {"eos.gama=1"});
  (void)misspelt.child("eos").number("gamma", Range::any(), "1");
  (void)misspelt.list("conduits")[0].number("friction", Range::any(), "1");
  (void)misspelt.list("charges")[0].number("mass", Range::any(), "kg");
  CHECK_THROWS_WITH(misspelt.checkUnknownKeys(), Catch::Contains("eos.gama") &&
                                                     Catch::Contains("--set eos.gama=1") &&
                                                     Catch::Contains("gamma"));
  CHECK_THROWS_AS(InputNode::loadFile(path.string(), {"conduits.vent.friction=1"}), InputError);
  CHECK_THROWS_AS(InputNode::loadFile(path.string(), {"eos=1"}), InputError);
  std::filesystem::remove(path);
}

TEST_CASE("Overrides reach keys and blocks the file leaves at their defaults", "[io][input]") {
  const auto path = std::filesystem::temp_directory_path() / "blast_override_default_test.yaml";
  {
    std::ofstream out(path);
    out << "eos: {gamma: 1.2}\nconduits:\n  - name: muzzle\n    length: 1.0\n";
  }
  const auto root = InputNode::loadFile(
      path.string(), {"eos.gas_constant=287", "conduits.muzzle.friction=0.02", "solver.time_step=1e-3"});
  CHECK(root.child("eos").number("gamma", Range::any(), "1") == 1.2);
  CHECK(root.child("eos").number("gas_constant", 264.0, Range::positive(), "J/(kg K)") == 287.0);
  const auto conduit = root.list("conduits")[0];
  CHECK(conduit.text("name") == "muzzle");
  CHECK(conduit.number("length", Range::positive(), "m") == 1.0);
  CHECK(conduit.number("friction", 0.0, Range::nonNegative(), "1") == 0.02);
  const auto solver = root.optionalChild("solver");
  REQUIRE(solver.has_value());
  CHECK(solver->number("time_step", 0.0, Range::nonNegative(), "s") == 1e-3);
  CHECK_NOTHROW(root.checkUnknownKeys());
  // A value out of range names the key as a written one would.
  const auto bad = InputNode::loadFile(path.string(), {"eos.gas_constant=-1"});
  CHECK_THROWS_WITH((void)bad.child("eos").number("gas_constant", 264.0, Range::positive(), "J/(kg K)"),
                    Catch::Contains("eos.gas_constant") && Catch::Contains("out of range"));
  // A list entry must exist: --set does not invent chambers, conduits or charges.
  CHECK_THROWS_WITH(InputNode::loadFile(path.string(), {"conduits.vent.friction=1"}),
                    Catch::Contains("no list entry"));
  CHECK_THROWS_WITH(InputNode::loadFile(path.string(), {"charges.0.mass=1"}),
                    Catch::Contains("adds no list entries"));
  std::filesystem::remove(path);
}

TEST_CASE("InputNode refuses YAML that yaml-cpp would read leniently", "[io][input]") {
  // Each: the text, the line the message must name, and words it must contain.
  struct Case {
    std::string text;
    int line;
    std::string words;
  };
  const std::vector<Case> cases{
      {"a: 1\nb: 2\na: 3\n", 3, "key 'a': duplicate key (first written at line 1)"},
      {"a: {b: 1, b: 2}\n", 1, "key 'a.b': duplicate key"},
      {"a: 1\n...\nb: 2\n", 3, "a second YAML document"},
      {"a: 1\n---\nb: 2\n", 3, "a second YAML document"},
      {"a: !custom 1\n", 1, "key 'a': YAML tags ('!custom') are not read"},
      {"a: !!str 1\n", 1, "YAML tags"},
      {"a:\nb: 1\n", 1, "key 'a': empty value"},
      {"a: [1, ~]\n", 1, "key 'a[1]': empty list entry"},
      {"[1, 2]: 3\n", 1, "a key must be a plain name"},
  };
  for (const auto &c : cases) {
    INFO(c.text);
    const std::string message = messageOf([&] { (void)InputNode::fromString(c.text, "m.yaml"); });
    CHECK_THAT(message, Catch::Contains("m.yaml:" + std::to_string(c.line)));
    CHECK_THAT(message, Catch::Contains(c.words));
  }
  // Hexadecimal numbers are refused where a number is read (std::stod would take them).
  const auto root = InputNode::fromString("a: 0x10\nb: 0x1p4\n", "m.yaml");
  CHECK_THAT(messageOf([&] { (void)root.number("a", Range::any(), "m"); }),
             Catch::Contains("'0x10' is not a number (in decimal)"));
  CHECK_THAT(messageOf([&] { (void)root.number("b", Range::any(), "m"); }), Catch::Contains("m.yaml:2"));
  // A number in quotes is a string (strict YAML), in either kind of quotes, and in a list.
  const auto quoted = InputNode::fromString("a: \"110\"\nb: '2'\nc: [1, \"3\"]\nd: 4\n", "m.yaml");
  CHECK_THAT(
      messageOf([&] { (void)quoted.number("a", Range::positive(), "J/m^2"); }),
      Catch::Contains("m.yaml:1: key 'a': '110' is in quotes, a string; write the number without them"));
  CHECK_THAT(messageOf([&] { (void)quoted.integer("b", Range::positive()); }), Catch::Contains("m.yaml:2"));
  CHECK_THAT(messageOf([&] { (void)quoted.numbers("c", Range::any(), "m"); }),
             Catch::Contains("'3' is in quotes"));
  CHECK(quoted.number("d", Range::positive(), "m") == 4.0);
  // A trailing document end alone is harmless.
  CHECK_NOTHROW(InputNode::fromString("a: 1\n...\n", "m.yaml"));
}

TEST_CASE("InputNode refuses an alias bomb before expanding it", "[io][input]") {
  // Nine levels of ten aliases each: 1e9 values from a few hundred bytes.
  std::ostringstream text;
  text << "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level) {
    text << 'l' << level << ": &l" << level << " [";
    for (int k = 0; k < 10; ++k) {
      text << (k > 0 ? ", *l" : "*l") << level - 1;
    }
    text << "]\n";
  }
  CHECK_THAT(messageOf([&] { (void)InputNode::fromString(text.str(), "m.yaml"); }),
             Catch::Contains("expands to more than"));
}

TEST_CASE("InputNode refuses a file past 4 MiB before parsing it", "[io][input]") {
  const auto path = std::filesystem::temp_directory_path() / "blast_input_oversized.yaml";
  {
    std::ofstream out(path);
    out << "title: big\njunk: [";
    for (int k = 0; k < 1'500'000; ++k) {
      out << (k > 0 ? ", 1" : "1");
    }
    out << "]\n";
  }
  const std::string message = messageOf([&] { (void)InputNode::loadFile(path.string()); });
  std::filesystem::remove(path);
  CHECK_THAT(message,
             Catch::Contains("blast_input_oversized.yaml") && Catch::Contains("at most 4194304 bytes"));
}

namespace {
// A model file and the tables it names, in a fresh folder.
std::filesystem::path writeFiles(const std::string &folder,
                                 const std::vector<std::pair<std::string, std::string>> &files) {
  const auto directory = std::filesystem::temp_directory_path() / folder;
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  for (const auto &[name, text] : files) {
    std::ofstream(directory / name) << text;
  }
  return directory;
}
} // namespace

TEST_CASE("A list written as a table reads as the same list in YAML", "[io][input][table]") {
  const std::string yamlList = "items:\n"
                               "  - {name: a, volume: 1.5, flag: true}\n"
                               "  - {name: 'b, c', volume: 2.5}\n";
  const auto directory =
      writeFiles("blast_table_test", {{"list.yaml", yamlList},
                                      {"table.yaml", "# the same list\nitems: {table: items.csv}\n"},
                                      {"items.csv", "# two items\nname, volume, flag\n\n"
                                                    "a, 1.5, true\n\"b, c\", 2.5,\n"}});
  std::vector<std::string> described;
  for (const char *file : {"list.yaml", "table.yaml"}) {
    INFO(file);
    const auto root = InputNode::loadFile((directory / file).string());
    const auto items = root.list("items");
    REQUIRE(items.size() == 2);
    CHECK(items[0].text("name") == "a");
    CHECK(items[0].number("volume", Range::positive(), "m^3") == 1.5);
    CHECK(items[0].flag("flag", false));
    CHECK(items[1].text("name") == "b, c");
    CHECK(items[1].number("volume", Range::positive(), "m^3") == 2.5);
    // An empty cell leaves the key out: its default applies.
    CHECK_FALSE(items[1].flag("flag", false));
    CHECK_NOTHROW(root.checkUnknownKeys());
    std::string text;
    for (const auto &key : root.keysRead()) {
      text += key.path + "=" + key.value + ";";
    }
    described.push_back(text);
  }
  // --keys and the restart check see the same keys and values either way.
  CHECK(described[0] == described[1]);
  std::filesystem::remove_all(directory);
}

TEST_CASE("A table's errors name the table file, its line and the key", "[io][input][table]") {
  const auto directory = writeFiles("blast_table_errors", {{"m.yaml", "items: {table: items.csv}\n"},
                                                           {"items.csv", "name,volume,speed\n"
                                                                         "a,1.0,3\n"
                                                                         "b,-2.0,4\n"}});
  const std::string table = (directory / "items.csv").string();
  const auto root = InputNode::loadFile((directory / "m.yaml").string());
  const auto items = root.list("items");
  CHECK_THAT(messageOf([&] { (void)items[1].number("volume", Range::positive(), "m^3"); }),
             Catch::Contains(table + ":3: key 'items[1].volume'") && Catch::Contains("out of range") &&
                 Catch::Contains("(0, inf) [m^3]"));
  // A column no reader takes is an unknown key at its line of the table.
  (void)items[0].number("volume", Range::positive(), "m^3");
  CHECK_THAT(messageOf([&] { root.checkUnknownKeys(); }),
             Catch::Contains(table + ":2: key 'items[0].name'") && Catch::Contains("unknown key"));
  (void)items[0].text("name");
  (void)items[1].text("name");
  (void)items[1].number("volume", 1.0, Range::any(), "m^3");
  CHECK_THAT(messageOf([&] { root.checkUnknownKeys(); }),
             Catch::Contains(table + ":2: key 'items[0].speed'") &&
                 Catch::Contains("allowed here: name, volume"));
  // --set reaches an entry of a table by its name or index.
  const auto changed =
      InputNode::loadFile((directory / "m.yaml").string(), {"items.b.volume=7", "items.0.speed=9"});
  CHECK(changed.list("items")[1].number("volume", Range::positive(), "m^3") == 7.0);
  CHECK(changed.list("items")[0].number("speed", Range::any(), "m/s") == 9.0);
  CHECK_THAT(
      messageOf([&] { (void)InputNode::loadFile((directory / "m.yaml").string(), {"items.z.volume=1"}); }),
      Catch::Contains(table) && Catch::Contains("no list entry"));

  // Tables that cannot be read.
  struct Case {
    std::string csv;
    std::string words;
  };
  const std::vector<Case> cases{
      {"name,volume\na,1,2\n",
       "items.csv:2: key 'items.table': the line has 3 values; the header names 2 keys"},
      {"name,name\na,1\n", "items.csv:1: key 'items.table': the header names 'name' twice"},
      {"name,vol ume\n",
       "items.csv:1: key 'items.table': column 2 of the header: 'vol ume' is not a key name"},
      {"name\n\"a\n", "items.csv:2: key 'items.table': a double quote is not closed"},
      {"# only a comment\n", "items.csv: key 'items.table': the table has no header line"},
  };
  for (const auto &c : cases) {
    INFO(c.csv);
    std::ofstream(directory / "items.csv") << c.csv;
    CHECK_THAT(messageOf([&] { (void)InputNode::loadFile((directory / "m.yaml").string()).list("items"); }),
               Catch::Contains(c.words));
  }
  std::filesystem::remove(directory / "items.csv");
  CHECK_THAT(messageOf([&] { (void)InputNode::loadFile((directory / "m.yaml").string()).list("items"); }),
             Catch::Contains("items.csv") && Catch::Contains("cannot open the table file"));
  const auto extra = InputNode::fromString("items: {table: x.csv, more: 1}\n", "m.yaml");
  CHECK_THAT(messageOf([&] { (void)extra.list("items"); }),
             Catch::Contains("m.yaml:1: key 'items'") && Catch::Contains("{table: FILE.csv} alone"));
  std::filesystem::remove_all(directory);
}
