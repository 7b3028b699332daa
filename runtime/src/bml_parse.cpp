// Reading BML 1.0 blocks with pugixml (docs/bml.md). pugixml knows nothing of
// namespaces, so the prefixes bound on the <bml> element are resolved here.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <pugixml.hpp>

#include "vh/base/line_index.h"
#include "vh/runtime/bml.h"

namespace vh::runtime {
namespace {

// Names echoed in messages are cut to this many bytes.
constexpr std::size_t kEcho = 40;
constexpr int kMaxRepetition = 10;

std::string echo(std::string_view s) {
  return s.size() <= kEcho ? std::string(s) : std::string(s.substr(0, kEcho)) + "…";
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

std::optional<double> number(std::string_view s) {
  std::string t = trim(s);
  if (t.empty()) return std::nullopt;
  double v = 0.0;
  const char* begin = t.data() + (t[0] == '+' ? 1 : 0);
  auto [p, ec] = std::from_chars(begin, t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// The BML 1.0 name of a sync attribute, or empty if it is not one.
std::string sync_name(std::string_view a) {
  std::string n;
  for (char c : a)
    if (c != '_' && c != '-') n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (std::string_view s : kBmlSyncs) {
    std::string l;
    for (char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (l == n) return std::string(s);
  }
  return {};
}

class Reader {
 public:
  Reader(std::string_view text, const std::string& file, SourceLoc first)
      : text_(text), file_(file), first_(first), lines_(text) {}

  BmlBlock read();

 private:
  SourceLoc at(std::ptrdiff_t offset) const {
    SourceLoc l = lines_.locate(file_, offset < 0 ? 0 : static_cast<std::size_t>(offset));
    if (first_.line > 0) {
      if (l.line == 1) l.column += first_.column - 1;
      l.line += first_.line - 1;
    }
    return l;
  }
  SourceLoc at(const pugi::xml_node& n) const { return at(n.offset_debug()); }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& message) const {
    throw InputError(at(n), message);
  }
  void warn(const std::string& type, const std::string& text) { block_.warnings.emplace_back(type, text); }

  // The namespace URI of a prefixed name ("vh:manner" → its URI), "" when
  // unprefixed, nullopt when the prefix is bound to nothing.
  std::optional<std::string> ns_of(std::string_view name) const {
    const auto colon = name.find(':');
    if (colon == std::string_view::npos) return std::string();
    auto it = prefixes_.find(std::string(name.substr(0, colon)));
    if (it == prefixes_.end()) return std::nullopt;
    return it->second;
  }
  static std::string local(std::string_view name) {
    const auto colon = name.find(':');
    return std::string(colon == std::string_view::npos ? name : name.substr(colon + 1));
  }

  BmlRef ref(const pugi::xml_node& n, std::string_view value) const;
  void read_children(const pugi::xml_node& parent, bool required);
  void read_behaviour(const pugi::xml_node& n, const std::string& name, bool required);
  void read_constraint(const pugi::xml_node& n);
  void read_speech(const pugi::xml_node& n, BmlBehaviour& b);
  void read_stance(const pugi::xml_node& n, BmlBehaviour& b);
  void count_ref(const pugi::xml_node& n) {
    if (++refs_ > kMaxBmlConstraintRefs)
      fail(n, "more than " + std::to_string(kMaxBmlConstraintRefs) + " sync references in one block");
  }

  std::string_view text_;
  std::string file_;
  SourceLoc first_;
  LineIndex lines_;
  BmlBlock block_;
  std::map<std::string, std::string> prefixes_;
  std::set<std::string> ids_;
  std::size_t refs_ = 0;
};

// "beh1:stroke", "bml1:beh1:stroke+0.5", "s1:tm2 - 0.2" or "1.5".
BmlRef Reader::ref(const pugi::xml_node& n, std::string_view value) const {
  BmlRef r;
  r.loc = at(n);
  r.text = trim(value);
  if (auto t = number(value)) {
    if (*t < 0.0) fail(n, "expected a time of 0 s or more, got '" + echo(r.text) + "'");
    r.offset = *t;
    return r;
  }
  std::string s = r.text;
  // The offset: a '+' or '-' after the sync name followed by a number (a
  // sync name may itself hold '-', as in "stroke-start").
  const auto colon = s.rfind(':');
  for (auto sign = s.find_first_of("+-", colon == std::string::npos ? 0 : colon); sign != std::string::npos;
       sign = s.find_first_of("+-", sign + 1)) {
    if (auto off = number(s.substr(sign + 1)); off && *off >= 0.0) {
      r.offset = s[sign] == '-' ? -*off : *off;
      s = trim(s.substr(0, sign));
      break;
    }
  }
  std::vector<std::string> parts;
  std::stringstream ss(s);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(trim(p));
  if (parts.size() == 3 && parts[0] == block_.id) parts.erase(parts.begin());
  else if (parts.size() == 3)
    fail(n, "'" + echo(r.text) + "' refers to block '" + echo(parts[0]) +
                "'; references between blocks are not supported (use composition=\"APPEND\")");
  if (parts.size() != 2 || parts[0].empty() || parts[1].empty())
    fail(n, "expected a sync reference 'behaviour:sync' (e.g. 'g1:stroke') or a time in seconds, got '" +
                echo(r.text) + "'");
  r.behaviour = parts[0];
  const std::string std_name = sync_name(parts[1]);
  r.sync = std_name.empty() ? parts[1] : std_name;
  return r;
}

void Reader::read_speech(const pugi::xml_node& n, BmlBehaviour& b) {
  pugi::xml_node text;
  for (pugi::xml_node c : n.children())
    if (c.type() == pugi::node_element && local(c.name()) == "text") text = c;
  if (!text) fail(n, "a <speech> needs a <text> element with the words to say");
  for (pugi::xml_node c : text.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      std::stringstream ws(c.value());
      for (std::string w; ws >> w;) {
        if (b.words.size() == kMaxBmlWords)
          fail(c, "a speech of more than " + std::to_string(kMaxBmlWords) + " words");
        b.words.push_back(w);
      }
    } else if (c.type() == pugi::node_element && local(c.name()) == "sync") {
      std::string id = trim(c.attribute("id").value());
      if (id.empty()) fail(c, "a <sync> in a speech text needs an id");
      if (std::any_of(b.text_syncs.begin(), b.text_syncs.end(), [&](const auto& s) { return s.first == id; }) ||
          !sync_name(id).empty())
        fail(c, "sync id '" + echo(id) + "' is used twice in speech '" + echo(b.id) + "' (or is a standard sync)");
      b.text_syncs.emplace_back(id, b.words.size());
    } else if (c.type() == pugi::node_element) {
      warn("unknown_element", "'" + echo(c.name()) + "' in the text of speech '" + b.id + "' is ignored");
    }
  }
  if (b.words.empty()) fail(text, "speech '" + echo(b.id) + "' has no words to say");
}

// BML 1.0 gives a posture's stance as a child, <stance type="SITTING"/>
// (the attribute stance="SITTING" is read too); its <pose> children, the
// limbs' own lexemes, are not performed.
void Reader::read_stance(const pugi::xml_node& n, BmlBehaviour& b) {
  for (pugi::xml_node c : n.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string name = local(c.name());
    if (name == "stance") {
      b.lexeme = trim(c.attribute("type").value());
      std::transform(b.lexeme.begin(), b.lexeme.end(), b.lexeme.begin(), ::toupper);
    } else {
      warn("unknown_element", "<" + echo(c.name()) + "> in posture '" + b.id + "' at " + at(c).str() +
                                  " is not performed (only the stance is)");
    }
  }
  if (b.lexeme.empty()) fail(n, "posture '" + echo(b.id) + "' needs a stance: <stance type=\"SITTING\"/> or stance=\"STANDING\"");
}

void Reader::read_behaviour(const pugi::xml_node& n, const std::string& name, bool required) {
  using K = BmlBehaviour::Kind;
  static const std::pair<std::string_view, K> kKinds[] = {
      {"gaze", K::Gaze},         {"gazeShift", K::GazeShift}, {"locomotion", K::Locomotion},
      {"gesture", K::Gesture},   {"pointing", K::Pointing},   {"head", K::Head},
      {"speech", K::Speech},     {"wait", K::Wait},           {"posture", K::Posture},
      {"postureShift", K::Posture}, {"faceLexeme", K::Face},  {"faceFacs", K::Face},
      {"faceShift", K::Face}};
  std::optional<K> kind;
  for (const auto& [k, v] : kKinds)
    if (k == name) kind = v;
  std::string id = trim(n.attribute("id").value());
  if (!kind) {
    // Core behaviours vhuman has no body for (face, posture, …) and anything
    // else: skipped with a warning; inside <required> the block cannot run.
    warn(required ? "required" : "unknown_behavior",
         "<" + echo(name) + (id.empty() ? "" : " id=\"" + echo(id) + "\"") + "> at " + at(n).str() +
             " is not a behaviour vhuman performs; " + (required ? "it is required, so the block fails" : "skipped"));
    return;
  }
  if (id.empty()) fail(n, "<" + name + "> needs an id (BML requires one on every behaviour)");
  if (!ids_.insert(id).second) fail(n, "id '" + echo(id) + "' is used by two behaviours in block '" + block_.id + "'");
  if (block_.behaviours.size() == kMaxBmlBehaviours)
    fail(n, "more than " + std::to_string(kMaxBmlBehaviours) + " behaviours in one block");
  BmlBehaviour b;
  b.kind = *kind;
  b.id = id;
  b.element = name;
  b.required = required;
  b.loc = at(n);
  for (pugi::xml_attribute a : n.attributes()) {
    const std::string an = a.name();
    const std::string value = trim(a.value());
    if (an == "id" || an.rfind("xmlns", 0) == 0) continue;
    auto ns = ns_of(an);
    if (ns && !ns->empty()) {
      if (*ns == kVhBmlNamespace && (local(an) == "manner" || local(an) == "effort")) {
        b.manner = value;
        continue;
      }
      warn("unknown_namespace", "attribute '" + echo(an) + "' of '" + id + "' is in a namespace vhuman does not read (" +
                                    echo(*ns) + "); ignored");
      continue;
    }
    if (!ns) {
      warn("unknown_namespace", "attribute '" + echo(an) + "' of '" + id + "' has an undeclared prefix; ignored");
      continue;
    }
    if (std::string s = sync_name(an); !s.empty()) {
      if (std::any_of(b.syncs.begin(), b.syncs.end(), [&](const auto& x) { return x.first == s; }))
        fail(n, "sync '" + s + "' of '" + id + "' is given twice");
      count_ref(n);
      b.syncs.emplace_back(s, ref(n, value));
      continue;
    }
    if (an == "target") b.target = value;
    else if (an == "lexeme") {
      b.lexeme = value;
      std::transform(b.lexeme.begin(), b.lexeme.end(), b.lexeme.begin(), ::toupper);
    } else if (an == "mode") {
      b.mode = value;
      std::transform(b.mode.begin(), b.mode.end(), b.mode.begin(), ::toupper);
    } else if (an == "influence") {
      b.influence = value;
      std::transform(b.influence.begin(), b.influence.end(), b.influence.begin(), ::toupper);
    } else if (an == "stance" && b.kind == K::Posture) {
      b.lexeme = value;
      std::transform(b.lexeme.begin(), b.lexeme.end(), b.lexeme.begin(), ::toupper);
    } else if (an == "au" && b.kind == K::Face) {
      auto v = number(value);
      if (!v || *v < 1 || *v > 99 || std::floor(*v) != *v)
        fail(n, "expected au to be a FACS action unit number from 1 to 99, got '" + echo(value) + "'");
      b.lexeme = "AU" + std::to_string(static_cast<int>(*v));
    } else if (an == "side" && b.kind == K::Face) {
      b.mode = value;
      std::transform(b.mode.begin(), b.mode.end(), b.mode.begin(), ::toupper);
    } else if (an == "manner") {
      b.lexeme = value;
      std::transform(b.lexeme.begin(), b.lexeme.end(), b.lexeme.begin(), ::toupper);
    } else if (an == "repetition") {
      auto v = number(value);
      if (!v || *v < 1 || *v > kMaxRepetition || std::floor(*v) != *v)
        fail(n, "expected repetition to be a whole number from 1 to " + std::to_string(kMaxRepetition) + ", got '" +
                    echo(value) + "'");
      b.repetition = static_cast<int>(*v);
    } else if (an == "amount") {
      auto v = number(value);
      if (!v || *v < 0.0 || *v > 1.0) fail(n, "expected amount from 0 to 1, got '" + echo(value) + "'");
      b.amount = *v;
    } else if (an == "duration") {
      auto v = number(value);
      if (!v || *v < 0.0 || *v > 3600.0) fail(n, "expected duration in seconds from 0 to 3600, got '" + echo(value) + "'");
      b.duration = v;
    } else {
      warn("unknown_attribute", "attribute '" + echo(an) + "' of <" + name + " id=\"" + id + "\"> is not used; ignored");
    }
  }
  if (b.kind == K::Speech) read_speech(n, b);
  if (b.kind == K::Posture) read_stance(n, b);
  block_.behaviours.push_back(std::move(b));
}

void Reader::read_constraint(const pugi::xml_node& n) {
  for (pugi::xml_node c : n.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string name = local(c.name());
    BmlConstraint k;
    if (name == "synchronize") k.kind = BmlConstraint::Kind::Synchronize;
    else if (name == "before") k.kind = BmlConstraint::Kind::Before;
    else if (name == "after") k.kind = BmlConstraint::Kind::After;
    else {
      warn("unknown_element", "<" + echo(c.name()) + "> in a <constraint> at " + at(c).str() + " is ignored");
      continue;
    }
    k.loc = at(c);
    if (pugi::xml_attribute r = c.attribute("ref")) {
      count_ref(c);
      k.ref = ref(c, r.value());
    } else if (k.kind != BmlConstraint::Kind::Synchronize) {
      fail(c, "<" + name + "> needs a ref: the sync point the others come " + name);
    }
    for (pugi::xml_node s : c.children()) {
      if (s.type() != pugi::node_element) continue;
      if (local(s.name()) != "sync" || !s.attribute("ref")) fail(s, "expected <sync ref=\"behaviour:sync\"/>");
      count_ref(s);
      k.syncs.push_back(ref(s, s.attribute("ref").value()));
    }
    if (k.syncs.size() + (k.ref ? 1 : 0) < 2) fail(c, "<" + name + "> needs at least two sync points to relate");
    block_.constraints.push_back(std::move(k));
  }
}

void Reader::read_children(const pugi::xml_node& parent, bool required) {
  for (pugi::xml_node n : parent.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string full = n.name();
    auto ns = ns_of(full);
    const std::string name = local(full);
    if (!ns) {
      warn("unknown_namespace", "<" + echo(full) + "> at " + at(n).str() + " has an undeclared prefix; skipped");
      continue;
    }
    // Elements in vhuman's namespace, or BMLA's interrupt, are extensions;
    // any other namespace's are someone else's behaviours.
    const bool ours = ns->empty() || *ns == kBmlNamespace;
    if (name == "interrupt" && (ours || *ns == kVhBmlNamespace || ns->find("bmla") != std::string::npos)) {
      std::string target = trim(n.attribute("target").value());
      if (target.empty()) fail(n, "<interrupt> needs a target: the id of the block to stop");
      block_.interrupts.push_back(target);
      continue;
    }
    if (!ours) {
      warn("unknown_namespace", "<" + echo(full) + "> at " + at(n).str() + " is in a namespace vhuman does not read (" +
                                    echo(*ns) + "); skipped");
      continue;
    }
    if (name == "required") {
      if (required) fail(n, "<required> inside <required>");
      read_children(n, true);
    } else if (name == "constraint") {
      read_constraint(n);
    } else {
      read_behaviour(n, name, required);
    }
  }
}

BmlBlock Reader::read() {
  if (text_.size() > kMaxBmlBytes)
    throw InputError(at(0), "a BML block of " + std::to_string(text_.size()) + " bytes; at most " +
                                std::to_string(kMaxBmlBytes) + " are read");
  pugi::xml_document doc;
  pugi::xml_parse_result res = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!res) throw InputError(at(res.offset), std::string("malformed XML: ") + res.description());
  pugi::xml_node root = doc.document_element();
  if (!root) throw InputError(at(0), "expected a <bml> block, got no element");
  for (pugi::xml_attribute a : root.attributes()) {
    const std::string an = a.name();
    if (an.rfind("xmlns:", 0) == 0) prefixes_[an.substr(6)] = a.value();
  }
  // vh: works undeclared too: the attribute is vhuman's whatever it is bound to.
  prefixes_.try_emplace("vh", std::string(kVhBmlNamespace));
  if (local(root.name()) != "bml") fail(root, "expected a <bml> block, got <" + echo(root.name()) + ">");
  if (pugi::xml_attribute x = root.attribute("xmlns"); x && std::string_view(x.value()) != kBmlNamespace)
    warn("unknown_namespace", std::string("the block's namespace is '") + echo(x.value()) + "', not BML 1.0's (" +
                                  std::string(kBmlNamespace) + "); read as BML 1.0");
  block_.loc = at(root);
  block_.id = trim(root.attribute("id").value());
  if (block_.id.empty()) fail(root, "a <bml> block needs an id (BML requires one; feedback names the block by it)");
  if (block_.id.find(':') != std::string::npos) fail(root, "a block id may not contain ':', got '" + echo(block_.id) + "'");
  block_.character = trim(root.attribute("characterId").value());
  std::string comp = trim(root.attribute("composition").value());
  std::transform(comp.begin(), comp.end(), comp.begin(), ::toupper);
  if (comp.empty() || comp == "MERGE") block_.composition = BmlBlock::Composition::Merge;
  else if (comp == "APPEND") block_.composition = BmlBlock::Composition::Append;
  else if (comp == "REPLACE") block_.composition = BmlBlock::Composition::Replace;
  else fail(root, "expected composition MERGE, APPEND or REPLACE, got '" + echo(comp) + "'");
  for (pugi::xml_attribute a : root.attributes()) {
    const std::string an = a.name();
    auto ns = ns_of(an);
    if (an.find(':') == std::string::npos || an.rfind("xmlns", 0) == 0 || !ns) continue;
    if (local(an) == "appendAfter" && (*ns == kVhBmlNamespace || ns->find("bmla") != std::string::npos)) {
      std::string list = a.value();
      std::replace(list.begin(), list.end(), ',', ' ');
      std::stringstream ids(list);
      for (std::string b; ids >> b;) block_.append_after.push_back(b);
    } else {
      warn("unknown_attribute", "attribute '" + echo(an) + "' of the block is not read; ignored");
    }
  }
  read_children(root, false);
  return std::move(block_);
}

}  // namespace

std::optional<double> BmlTiming::offset(std::string_view sync) const {
  for (const auto& [name, t] : syncs)
    if (name == sync) return t;
  return std::nullopt;
}

BmlBlock parse_bml(std::string_view text, const std::string& file, SourceLoc first) {
  return Reader(text, file, first).read();
}

BmlBlock load_bml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path}, "cannot open the BML file");
  std::string text(kMaxBmlBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBmlBytes)
    throw InputError({path}, "a BML file over " + std::to_string(kMaxBmlBytes) + " bytes; at most that is read");
  return parse_bml(text, path);
}

}  // namespace vh::runtime
