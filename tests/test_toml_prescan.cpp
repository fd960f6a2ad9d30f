// The nesting pre-scan (core/toml_depth.h) reads strings as TOML v1.0 does: no
// string form hides a key, a bracket or a line from it, and nothing inside a string
// counts as nesting. Each string form of the spec's examples is checked both ways:
// followed by a key too deep it is refused by the pre-scan, followed by a shallow one
// it passes the pre-scan and toml++ parses it to the spec's value.

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "input_error.h"
#include "toml_depth.h"
#include "toml_input.h"

using isbs::check_toml_depth;
using isbs::kMaxTomlDepth;
using isbs::parse_toml;

namespace {

/// A line `a.a.….a = 1`: a dotted key of `parts` parts.
std::string dotted_key(int parts) {
    std::string key = "a";
    for (int i = 1; i < parts; ++i) key += ".a";
    return key + " = 1\n";
}

/// The audit's reproduction (issue 22): a multi-line string closed by four delimiters
/// (`quote` three times, then once more as content), then a dotted key of 35,000 parts.
std::string audit_reproduction(char quote) {
    const std::string delimiter(3, quote);
    return "q = " + delimiter + "a" + delimiter + quote + "\n" + dotted_key(35000);
}

/// The line the pre-scan must name for a key after `prefix`.
int line_after(const std::string& prefix) {
    return 1 + static_cast<int>(std::count(prefix.begin(), prefix.end(), '\n'));
}

/// A string as written in TOML, and the text it stands for.
struct StringForm {
    std::string toml;
    std::string value;
};

/// The examples of the TOML v1.0 spec's "String" section, in its order, then the
/// closing forms and escapes next to a delimiter that a scan gets wrong.
const std::vector<StringForm>& string_forms() {
    static const std::vector<StringForm> forms = {
        {R"("I'm a string. \"You can quote me\". Name\tJos\u00E9\nLocation\tSF.")",
         "I'm a string. \"You can quote me\". Name\tJos\xC3\xA9\nLocation\tSF."},
        {"\"\"\"\nRoses are red\nViolets are blue\"\"\"", "Roses are red\nViolets are blue"},
        {R"("The quick brown fox jumps over the lazy dog.")", "The quick brown fox jumps over the lazy dog."},
        {"\"\"\"\nThe quick brown \\\n\n\n  fox jumps over \\\n    the lazy dog.\"\"\"",
         "The quick brown fox jumps over the lazy dog."},
        {"\"\"\"\\\n       The quick brown \\\n       fox jumps over \\\n       the lazy dog.\\\n       \"\"\"",
         "The quick brown fox jumps over the lazy dog."},
        {R"("""Here are two quotation marks: "". Simple enough.""")",
         R"(Here are two quotation marks: "". Simple enough.)"},
        {R"("""Here are three quotation marks: ""\".""")", R"(Here are three quotation marks: """.)"},
        {R"("""Here are fifteen quotation marks: ""\"""\"""\"""\"""\".""")",
         "Here are fifteen quotation marks: " + std::string(15, '"') + "."},
        {R"(""""This," she said, "is just a pointless statement."""")",
         R"("This," she said, "is just a pointless statement.")"},
        {R"('C:\Users\nodejs\templates')", R"(C:\Users\nodejs\templates)"},
        {R"('\\ServerX\admin$\system32\')", R"(\\ServerX\admin$\system32\)"},
        {R"('Tom "Dubs" Preston-Werner')", R"(Tom "Dubs" Preston-Werner)"},
        {R"('<\i\c*\s*>')", R"(<\i\c*\s*>)"},
        {R"('''I [dw]on't need \d{2} apples''')", R"(I [dw]on't need \d{2} apples)"},
        {"'''\nThe first newline is\ntrimmed in raw strings.\n   All other whitespace\n   is preserved.\n'''",
         "The first newline is\ntrimmed in raw strings.\n   All other whitespace\n   is preserved.\n"},
        {R"('''Here are fifteen quotation marks: """""""""""""""''')",
         "Here are fifteen quotation marks: " + std::string(15, '"')},
        {R"("Here are fifteen apostrophes: '''''''''''''''")", "Here are fifteen apostrophes: " + std::string(15, '\'')},
        {R"(''''That,' she said, 'is still pointless.'''')", R"('That,' she said, 'is still pointless.')"},
        // Closed by four and five delimiters, empty, and escapes right before a delimiter.
        {R"("""a"""")", R"(a")"},
        {R"("""a""""")", R"(a"")"},
        {R"('''a'''')", "a'"},
        {R"('''a''''')", "a''"},
        {R"("")", ""},
        {R"('')", ""},
        {R"("""""")", ""},
        {R"("""""""")", R"("")"},
        {R"('''''''')", "''"},
        {R"("a\\")", R"(a\)"},
        {R"("\"")", R"(")"},
        {R"("""a\"""")", R"(a")"},
        {R"("""a\\"""")", R"(a\")"},
        {R"("\U0001F600 \b\f\r\t \\ \"")", "\xF0\x9F\x98\x80 \b\f\r\t \\ \""},
        {"\"\"\"a \\  \n  \"\"\"\"", R"(a ")"},
        // Dots, brackets, braces and `#` inside strings are text.
        {"\"" + std::string(100, '[') + std::string(100, '{') + std::string(100, '.') + " # x\"",
         std::string(100, '[') + std::string(100, '{') + std::string(100, '.') + " # x"},
        {"'''\n[[t.u.v]]\nx.y.z = { a.b = [ [ ] ] } # \"\"\"\n'''",
         "[[t.u.v]]\nx.y.z = { a.b = [ [ ] ] } # \"\"\"\n"},
    };
    return forms;
}

}  // namespace

TEST_CASE("the audit's reproductions: a string closed by four delimiters hides no dotted key", "[toml][prescan]") {
    const std::string dir = isbs::test::make_temp_dir();
    for (const char quote : {'"', '\''}) {
        const std::string text = audit_reproduction(quote);
        INFO(text.substr(0, 16));
        CHECK_THROWS_WITH(check_toml_depth(text, "d.toml"),
                          "d.toml:2: nesting deeper than 64 levels (dotted keys, tables, arrays or inline tables)");
        std::ofstream(dir + "/d.toml") << text;
        const auto plan = isbs::test::run_isbs("plan d.toml", dir);
        CHECK(plan.exit_code == 2);
        CHECK_THAT(plan.err, Catch::Contains("d.toml:2: nesting deeper than 64 levels"));
    }
}

TEST_CASE("every string form of the TOML spec hides nothing from the pre-scan and is TOML", "[toml][prescan]") {
    for (const StringForm& form : string_forms()) {
        INFO("s = " << form.toml);
        const std::string document = "s = " + form.toml + "\n";
        CHECK_THROWS_WITH(check_toml_depth(document + dotted_key(kMaxTomlDepth + 1), "s.toml"),
                          Catch::StartsWith("s.toml:" + std::to_string(line_after(document)) + ": nesting deeper"));
        const std::string shallow = document + dotted_key(kMaxTomlDepth);
        CHECK_NOTHROW(check_toml_depth(shallow, "s.toml"));
        toml::table table;
        REQUIRE_NOTHROW(table = parse_toml(shallow, "s.toml"));
        CHECK(table["s"].value<std::string>() == form.value);
        CHECK(table["a"].is_table());
    }
}

TEST_CASE("the spec's invalid string forms are a syntax error, never a crash", "[toml][prescan]") {
    for (const std::string invalid : {R"("""Here are three quotation marks: """.""")",
                                      R"('''Here are fifteen apostrophes: '''''''''''''''''')"}) {
        INFO("s = " << invalid);
        const std::string document = "s = " + invalid + "\n";
        CHECK_THROWS_WITH(parse_toml(document + dotted_key(kMaxTomlDepth), "s.toml"),
                          Catch::StartsWith("s.toml:1:") && Catch::Contains("TOML syntax error"));
        CHECK_THROWS_AS(parse_toml(document + dotted_key(35000), "s.toml"), isbs::InputError);
    }
}

TEST_CASE("a single-line string or a comment ends at its line: the next line is scanned", "[toml][prescan]") {
    // Unterminated, a backslash before the newline, an escaped closing quote, and
    // comments holding delimiters: each is over at the end of its line.
    for (const std::string line : {"s = \"abc", "s = \"abc\\", "s = \"a\\\"", "s = 'abc", "s = 'a\\'b",
                                   "s = \"a\\\\\\\"", "s = 1 # \"\"\" '''", "# ''' \"\"\""}) {
        INFO(line);
        const std::string document = line + "\n";
        CHECK_THROWS_WITH(check_toml_depth(document + dotted_key(kMaxTomlDepth + 1), "u.toml"),
                          Catch::StartsWith("u.toml:2: nesting deeper"));
        CHECK_NOTHROW(check_toml_depth(document + dotted_key(kMaxTomlDepth), "u.toml"));
    }
    CHECK_THROWS_WITH(parse_toml("s = \"abc\n" + dotted_key(2), "u.toml"),
                      Catch::StartsWith("u.toml:1:") && Catch::Contains("TOML syntax error"));
}

TEST_CASE("CRLF line endings end strings and lines alike", "[toml][prescan]") {
    const std::string document = "s = \"\"\"a\r\nb\"\"\"\"\r\nt = 'c'\r\n";
    CHECK_THROWS_WITH(check_toml_depth(document + dotted_key(kMaxTomlDepth + 1), "c.toml"),
                      Catch::StartsWith("c.toml:4: nesting deeper"));
    const toml::table table = parse_toml(document + dotted_key(kMaxTomlDepth), "c.toml");
    CHECK(table["s"].value<std::string>() == "a\nb\"");
}

TEST_CASE("a quoted key part is one part, whatever it holds", "[toml][prescan]") {
    // `a."b.c".d` is three parts: a key of 64 parts with quoted ones full of dots passes, 65 do not.
    const std::string quoted = R"("x.y[z]{#}")", literal = "'x.y.z'";
    std::string key = "a";
    for (int i = 1; i < kMaxTomlDepth; ++i) key += "." + (i % 2 ? quoted : literal);
    const toml::table table = parse_toml(key + " = 1\n", "k.toml");
    CHECK(table["a"]["x.y[z]{#}"]["x.y.z"].is_table());
    CHECK_THROWS_WITH(check_toml_depth(key + ".b = 1\n", "k.toml"), Catch::StartsWith("k.toml:1: nesting deeper"));
    CHECK(parse_toml(R"(a."b.c".d = 1)", "k.toml")["a"]["b.c"]["d"].value<int>() == 1);
}

TEST_CASE("the deepest file the pre-scan lets through parses", "[toml][prescan]") {
    // A header of 64 parts; under it 63 inline tables, each under a key of 64 parts,
    // and 63 nested arrays: about 64 · 65 tables deep, what the limits allow at most.
    const std::string key = dotted_key(kMaxTomlDepth).substr(0, 2 * kMaxTomlDepth - 1);
    std::string text = "[" + key + "]\n" + key + " = ";
    for (int i = 1; i < kMaxTomlDepth; ++i) text += "{ " + key + " = ";
    text += "1" + std::string(kMaxTomlDepth - 1, '}') + "\nx = " + std::string(kMaxTomlDepth - 1, '[') + "{ " +
            key + " = 1 }" + std::string(kMaxTomlDepth - 1, ']') + "\n";
    CHECK_NOTHROW(parse_toml(text, "deep.toml"));
}
