// Checked TOML reading for case files: see case_reader.hpp.
#include "io/case_reader.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace sphrock {

namespace {

std::string fmt(double v) {
  return format_number(v);
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date or time";
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Splits "section.key" or "flaws[2].key" into the table path and the key.
void apply_override(toml::table& root, const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw CaseError("--set " + item + ": expected key=value, e.g. numerics.cfl=0.2");
  const std::string path = item.substr(0, eq), text = item.substr(eq + 1);
  const auto dot = path.rfind('.');
  if (dot == std::string::npos)
    throw CaseError("--set " + item + ": the key needs its section, e.g. numerics.cfl");
  std::string sect = path.substr(0, dot);
  const std::string key = path.substr(dot + 1);
  toml::table* t = nullptr;
  const auto br = sect.find('[');
  if (br != std::string::npos) {
    const std::string arr = sect.substr(0, br);
    const long idx = std::strtol(sect.c_str() + br + 1, nullptr, 10);
    auto* a = root[arr].as_array();
    if (!a || idx < 1 || std::size_t(idx) > a->size() || !(*a)[std::size_t(idx - 1)].is_table())
      throw CaseError("--set " + item + ": the case has no " + sect + " (" + arr +
                      " are numbered from 1; the case has " + std::to_string(a ? a->size() : 0) +
                      ")");
    t = (*a)[std::size_t(idx - 1)].as_table();
  } else {
    if (!root.contains(sect)) root.insert(sect, toml::table{});
    t = root[sect].as_table();
    if (!t) throw CaseError("--set " + item + ": " + sect + " is not a table");
  }
  // The value is TOML (a number, true, "text", [1, 2]); a bare word is taken as a string.
  const std::string origin = "--set " + item;
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + text, origin);
  } catch (const toml::parse_error&) {
    parsed = toml::parse("value = \"" + text + "\"", origin);
  }
  t->insert_or_assign(key, *parsed.get("value"));
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bd = std::max<std::size_t>(3, word.size() / 2) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < bd) bd = d, best = c;
  }
  return best;
}

// ---- Section ----

Section::Section(const CaseReader& r, const toml::table* t, std::string path)
    : reader_(r), table_(t), path_(std::move(path)) {}

bool Section::has(const std::string& key) const {
  return table_ && table_->contains(key);
}

std::string Section::where() const {
  return table_ ? reader_.where(*table_) : reader_.file();
}
std::string Section::where(const toml::node& n) const {
  return reader_.where(n);
}

std::string Section::at(const std::string& key) const {
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  std::string a = reader_.override_of(path_ + "." + key);
  if (a.empty()) a = n ? where(*n) : where();
  return a;
}

void Section::fail(const std::string& key, const std::string& why) const {
  throw CaseError(at(key) + ": " + path_ + "." + key + ": " + why);
}

void Section::declare(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
}

const toml::node* Section::node(const std::string& key) {
  declare(key);
  return table_ ? table_->get(key) : nullptr;
}

double Section::number(const std::string& key, double def, Range r) {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->is_number()) fail(key, std::string("must be a number, not ") + type_name(*n));
  const double v = n->value<double>().value_or(std::nan(""));
  if (!std::isfinite(v)) fail(key, "must be finite (got " + fmt(v) + ")");
  if (!r.contains(v)) fail(key, "must be " + r.str() + " (got " + fmt(v) + ")");
  return v;
}

double Section::required_number(const std::string& key, Range r) {
  if (!has(key)) {
    declare(key);
    throw CaseError(where() + ": " + path_ + "." + key + ": missing (required)");
  }
  return number(key, 0.0, r);
}

long Section::integer(const std::string& key, long def, long lo, long hi) {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->is_integer()) fail(key, std::string("must be an integer, not ") + type_name(*n));
  const long v = long(n->value<int64_t>().value_or(0));
  if (v < lo || v > hi)
    fail(key, "must be " + Range::closed(double(lo), double(hi)).str() + " (got " +
                  std::to_string(v) + ")");
  return v;
}

bool Section::boolean(const std::string& key, bool def) {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->is_boolean()) fail(key, std::string("must be true or false, not ") + type_name(*n));
  return *n->value<bool>();
}

std::string Section::string(const std::string& key, const std::string& def) {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->is_string()) fail(key, std::string("must be a string, not ") + type_name(*n));
  return *n->value<std::string>();
}

std::string Section::choice(const std::string& key, const std::string& def,
                            const std::vector<std::string>& options) {
  const std::string v = string(key, def);
  if (std::find(options.begin(), options.end(), v) == options.end()) {
    const std::string near = nearest(v, options);
    fail(key, "unknown value '" + v + "'" +
                  (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                  "; known: " + join(options));
  }
  return v;
}

Vec2 Section::vec2(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) throw CaseError(where() + ": " + path_ + "." + key + ": missing (required, [x, y])");
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
    fail(key, "must be two numbers [x, y]");
  const Vec2 v((*a)[0].value<double>().value_or(0), (*a)[1].value<double>().value_or(0));
  if (!v.allFinite()) fail(key, "must be finite");
  return v;
}

std::vector<Vec2> Section::vec2_list(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) throw CaseError(where() + ": " + path_ + "." + key + ": missing (required)");
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of [x, y] pairs");
  std::vector<Vec2> out;
  for (const toml::node& e : *a) {
    const toml::array* p = e.as_array();
    if (!p || p->size() != 2 || !(*p)[0].is_number() || !(*p)[1].is_number())
      fail(key, "must be an array of [x, y] pairs");
    out.emplace_back((*p)[0].value<double>().value_or(0), (*p)[1].value<double>().value_or(0));
    if (!out.back().allFinite()) fail(key, "must be finite");
  }
  return out;
}

std::vector<double> Section::number_list(const std::string& key, Range r) {
  const toml::node* n = node(key);
  std::vector<double> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, std::string("must be an array of numbers, not ") + type_name(*n));
  for (const toml::node& e : *a) {
    if (!e.is_number()) fail(key, "must be an array of numbers");
    const double v = e.value<double>().value_or(0);
    if (!r.contains(v)) fail(key, "every entry must be " + r.str() + " (got " + fmt(v) + ")");
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Section::string_list(const std::string& key,
                                              const std::vector<std::string>& options) {
  const std::vector<std::string> out = string_list_any(key);
  for (const std::string& v : out)
    if (std::find(options.begin(), options.end(), v) == options.end()) {
      const std::string near = nearest(v, options);
      fail(key, "unknown entry '" + v + "'" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                    "; known: " + join(options));
    }
  return out;
}

std::vector<std::string> Section::string_list_any(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<std::string> out;
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, std::string("must be an array of strings, not ") + type_name(*n));
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(key, "must be an array of strings");
    out.push_back(*e.value<std::string>());
  }
  return out;
}

void Section::finish() const {
  if (!table_) return;
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    const std::string near = nearest(key, known_);
    std::string at = reader_.override_of(path_ + "." + key);
    if (at.empty()) at = where(v);
    throw CaseError(at + ": " + path_ + "." + key + ": unknown key" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                    "; known keys: " + join(known_));
  }
}

// ---- CaseReader ----

CaseReader::CaseReader() = default;
CaseReader::~CaseReader() = default;
CaseReader::CaseReader(CaseReader&&) noexcept = default;

CaseReader CaseReader::from_file(const std::string& path,
                                 const std::vector<std::string>& overrides) {
  CaseReader r;
  r.file_ = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path + ": cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw CaseError(path + ": the case file is empty");
  try {
    r.root_ = std::make_unique<toml::table>(toml::parse(text, path));
  } catch (const toml::parse_error& e) {
    throw CaseError(path + ":" + std::to_string(e.source().begin.line) +
                    ": TOML syntax error: " + std::string(e.description()));
  }
  if (r.root_->empty()) throw CaseError(path + ": the case file is empty (no sections or keys)");
  for (const auto& o : overrides) {
    apply_override(*r.root_, o);
    r.overridden_.emplace_back(o.substr(0, o.find('=')), "--set " + o);
  }
  return r;
}

std::string CaseReader::where(const toml::node& n) const {
  const auto& s = n.source();
  const std::string f = s.path ? *s.path : file_;
  if (f.rfind("--set ", 0) == 0) return f;
  return s.begin.line ? f + ":" + std::to_string(s.begin.line) : f;
}

std::string CaseReader::override_of(const std::string& dotted_key) const {
  for (auto it = overridden_.rbegin(); it != overridden_.rend(); ++it)
    if (it->first == dotted_key) return it->second;
  return "";
}

Section CaseReader::section(const std::string& name, bool required) const {
  const toml::node* n = root_->get(name);
  if (!n) {
    if (required) throw CaseError(file_ + ": missing section [" + name + "]");
    return Section(*this, nullptr, name);
  }
  if (!n->is_table()) throw CaseError(where(*n) + ": " + name + " must be a table [" + name + "]");
  return Section(*this, n->as_table(), name);
}

std::vector<Section> CaseReader::array_of_tables(const std::string& name) const {
  std::vector<Section> out;
  const toml::node* n = root_->get(name);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) throw CaseError(where(*n) + ": " + name + " must be an array of tables [[" + name + "]]");
  for (std::size_t i = 0; i < a->size(); ++i) {
    if (!(*a)[i].is_table())
      throw CaseError(where((*a)[i]) + ": " + name + " entries must be tables [[" + name + "]]");
    out.emplace_back(*this, (*a)[i].as_table(), name + "[" + std::to_string(i + 1) + "]");
  }
  return out;
}

void CaseReader::check_sections(const std::vector<std::string>& sections) const {
  for (const auto& [k, v] : *root_) {
    const std::string key(k.str());
    if (std::find(sections.begin(), sections.end(), key) != sections.end()) continue;
    const std::string near = nearest(key, sections);
    throw CaseError(where(v) + ": " + key + ": unknown section or key" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                    "; known sections: " + join(sections));
  }
}

}  // namespace sphrock
