// protocol/RLLC.md §5 must list exactly the verbs of verbTable(), in order, with the same
// direction, fields (names, units, optionality) and moves-vehicle flag.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kestrel/protocol/verbs.h"

namespace kestrel::rllc {
namespace {

std::string trim(std::string s) {
    const auto a = s.find_first_not_of(' ');
    const auto b = s.find_last_not_of(' ');
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::string unquote(std::string s) {
    if (s.size() >= 2 && s.front() == '`' && s.back() == '`') return s.substr(1, s.size() - 2);
    return s;
}

std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::string cur;
    for (std::size_t i = 1; i < row.size(); ++i) {  // row starts with '|'
        if (row[i] == '|') {
            out.push_back(trim(cur));
            cur.clear();
        } else {
            cur += row[i];
        }
    }
    return out;
}

// The spec's notation for a verb's fields: `<x:m> <y:m> <z:m>`, `[<token>]`, `[<fields>...]`.
std::string renderFields(const VerbSpec& spec) {
    if (spec.fields.empty()) return "—";
    std::string out;
    for (const auto& f : spec.fields) {
        std::string core = "<" + std::string(f.name);
        if (!f.unit.empty()) core += ":" + std::string(f.unit);
        core += ">";
        if (f.kind == FieldKind::KeyValue) core += "...";
        if (f.optional) core = "[" + core + "]";
        if (!out.empty()) out += ' ';
        out += core;
    }
    return out;
}

struct Row {
    std::string verb, direction, fields, moves;
};

std::vector<Row> specTable() {
    std::ifstream in(KESTREL_RLLC_SPEC);
    EXPECT_TRUE(in) << "cannot open " << KESTREL_RLLC_SPEC;
    std::string line;
    bool in_section = false;
    bool in_table = false;
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) in_section = line.rfind("## 5.", 0) == 0;
        if (!in_section) continue;
        if (!in_table) {
            if (line.rfind("| verb | direction | fields | moves vehicle | summary |", 0) == 0) {
                in_table = true;
                std::getline(in, line);  // the |---| separator
            }
            continue;
        }
        if (line.empty() || line.front() != '|') break;
        const auto c = cells(line);
        EXPECT_EQ(c.size(), 5u) << line;
        if (c.size() < 4) continue;
        rows.push_back({unquote(c[0]), c[1], unquote(c[2]), c[3]});
    }
    EXPECT_TRUE(in_table) << "no verb table in §5 of " << KESTREL_RLLC_SPEC;
    return rows;
}

TEST(SpecTable, ListsExactlyTheVerbTableInOrder) {
    const auto rows = specTable();
    const auto table = verbTable();
    ASSERT_EQ(rows.size(), table.size());
    for (std::size_t i = 0; i < table.size(); ++i) {
        const VerbSpec& spec = table[i];
        SCOPED_TRACE(std::string(spec.verb));
        EXPECT_EQ(rows[i].verb, spec.verb);
        EXPECT_EQ(rows[i].direction, toString(spec.direction));
        EXPECT_EQ(rows[i].fields, renderFields(spec));
        EXPECT_EQ(rows[i].moves, spec.moves_vehicle ? "yes" : "no");
    }
}

TEST(SpecTable, EveryVerbHasItsOwnDescription) {
    // Beyond the table, each verb is described (and usually exemplified) in the prose.
    std::ifstream in(KESTREL_RLLC_SPEC);
    std::stringstream buf;
    buf << in.rdbuf();
    const std::string doc = buf.str();
    const auto table_end = doc.find("### 5.1");
    ASSERT_NE(table_end, std::string::npos);
    const std::string prose = doc.substr(table_end);
    for (const auto& spec : verbTable()) {
        const std::string v(spec.verb);
        const bool named = prose.find("**" + v + "**") != std::string::npos ||
                           prose.find("`" + v) != std::string::npos ||
                           prose.find("\n" + v + " ") != std::string::npos;
        EXPECT_TRUE(named) << v << " is not described after the table";
    }
}

}  // namespace
}  // namespace kestrel::rllc
