#include "ril_interpreter/lexicon.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace ril_interpreter {

LexiconError::LexiconError(const std::string& file, int line, const std::string& reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + reason),
      file_(file),
      line_(line),
      reason_(reason) {}

// Reads the YAML tree into a Lexicon, checking every entry once.
class LexiconLoader {
 public:
  LexiconLoader(Lexicon& lexicon, std::string file) : lex_(lexicon), file_(std::move(file)) {}

  void load(const YAML::Node& root) {
    if (!root.IsMap()) fail(root, "the lexicon must be a mapping with sections commands, "
                                  "directions, prepositions, counts, landmarks, english");
    checkKeys(root, {"commands", "directions", "prepositions", "counts", "landmarks", "english"});
    loadEnglish(required(root, "english", "the english section"));
    const YAML::Node directions = required(root, "directions", "the directions section");
    loadDirections(directions);
    if (!lex_.findDirection("FORWARD"))
      fail(directions, "directions must include FORWARD, the heading of a plain walk");
    const YAML::Node prepositions = required(root, "prepositions", "the prepositions section");
    loadPrepositions(prepositions);
    if (!lex_.findPreposition("AT"))
      fail(prepositions, "prepositions must include AT, the region of a plain position");
    loadCounts(required(root, "counts", "the counts section"));
    loadLandmarks(required(root, "landmarks", "the landmarks section"));
    loadCommands(required(root, "commands", "the commands section"));
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& reason) const {
    throw LexiconError(file_, lineOf(node), reason);
  }
  static int lineOf(const YAML::Node& node) {
    const YAML::Mark mark = node.Mark();
    return mark.line >= 0 ? mark.line + 1 : 0;
  }

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) {
    const YAML::Node node = map[key];
    if (!node) fail(map, "missing '" + key + "' (" + what + ")");
    return node;
  }

  void checkKeys(const YAML::Node& map, std::initializer_list<const char*> allowed) {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + key + "'; expected one of: " + list);
      }
    }
  }

  std::string scalar(const YAML::Node& node, const std::string& what) {
    if (!node || !node.IsScalar() || node.Scalar().empty())
      fail(node, what + " must be a non-empty string");
    return node.Scalar();
  }

  bool boolean(const YAML::Node& map, const std::string& key) {
    const YAML::Node node = map[key];
    if (!node) return false;
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
      fail(node, "'" + key + "' must be true or false");
    return value;
  }

  std::vector<std::pair<std::string, int>> phraseList(const YAML::Node& node,
                                                      const std::string& what) {
    if (!node.IsSequence()) fail(node, what + " must be a list of words or phrases");
    std::vector<std::pair<std::string, int>> out;
    for (const auto& item : node) out.emplace_back(scalar(item, "each of " + what), lineOf(item));
    return out;
  }

  void add(const std::string& phrase, const Meaning& meaning, int line) {
    lex_.addPhrase(phrase, meaning, file_, line);
  }

  void loadEnglish(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "'english' must be a mapping");
    checkKeys(node, {"verbs", "weak_verbs", "continuation", "clause_breaks", "until",
                     "destination", "determiners"});
    for (const auto& [word, line] : phraseList(required(node, "determiners", "articles"),
                                               "english.determiners")) {
      Meaning m;
      m.determiner = true;
      add(word, m, line);
      lex_.article_words_.push_back(normalizeWord(word));
    }
    const YAML::Node verbs = required(node, "verbs", "English verbs of each command");
    if (!verbs.IsMap()) fail(verbs, "'english.verbs' must map RIL commands to verb lists");
    for (const auto& kv : verbs) {
      const std::string name = kv.first.as<std::string>();
      const auto command = commandFromString(name);
      if (!command) fail(kv.first, "unknown RIL command '" + name + "' in english.verbs");
      for (const auto& [word, line] : phraseList(kv.second, "english.verbs." + name)) {
        Meaning m;
        m.verb = static_cast<int8_t>(*command);
        add(word, m, line);
      }
    }
    const auto flagged = [&](const char* key, bool Meaning::*flag) {
      for (const auto& [word, line] :
           phraseList(required(node, key, "English words"), std::string("english.") + key)) {
        Meaning m;
        m.*flag = true;
        add(word, m, line);
      }
    };
    flagged("weak_verbs", &Meaning::weak_verb);
    flagged("continuation", &Meaning::continuation);
    flagged("clause_breaks", &Meaning::clause_break);
    flagged("until", &Meaning::until);
    flagged("destination", &Meaning::destination);
  }

  void loadDirections(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "'directions' must map direction names to word lists");
    for (const auto& kv : node) {
      const std::string name = scalar(kv.first, "a direction name");
      Meaning m;
      m.direction = static_cast<int16_t>(lex_.directions_.size());
      lex_.directions_.push_back(name);
      add(name, m, lineOf(kv.first));
      for (const auto& [word, line] : phraseList(kv.second, "the words of direction " + name))
        add(word, m, line);
    }
  }

  void loadPrepositions(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "'prepositions' must map preposition names to entries");
    for (const auto& kv : node) {
      const std::string name = scalar(kv.first, "a preposition name");
      const YAML::Node& e = kv.second;
      if (!e.IsMap()) fail(e, "preposition " + name + " must be a mapping");
      checkKeys(e, {"relation", "class", "region", "binary", "conjunction", "side", "words"});
      PrepositionEntry p;
      p.name = name;
      p.relation = scalar(required(e, "relation", "TO, FROM, VIA, ALONG, AROUND or LOC"),
                          "preposition " + name + ": relation");
      const std::string cls = scalar(required(e, "class", "the relation class"),
                                     "preposition " + name + ": class");
      const auto relation_class = relationClassFromString(cls);
      if (!relation_class)
        fail(e["class"], "preposition " + name + ": class '" + cls +
                             "' must be one of goal, source, course, shape, location");
      p.relation_class = *relation_class;
      if (e["region"]) p.region = scalar(e["region"], "preposition " + name + ": region");
      p.binary = boolean(e, "binary");
      p.conjunction = boolean(e, "conjunction");
      p.side = boolean(e, "side");
      Meaning m;
      m.preposition = static_cast<int16_t>(lex_.prepositions_.size());
      lex_.prepositions_.push_back(p);
      add(name, m, lineOf(kv.first));
      for (const auto& [word, line] :
           phraseList(required(e, "words", "the words"), "the words of preposition " + name))
        add(word, m, line);
    }
  }

  void loadCounts(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "'counts' must map numbers to word lists");
    for (const auto& kv : node) {
      int value = 0;
      if (!YAML::convert<int>::decode(kv.first, value) || value < 1 || value > 99)
        fail(kv.first, "a count must be a number from 1 to 99");
      Meaning m;
      m.count = static_cast<int16_t>(value);
      for (const auto& [word, line] :
           phraseList(kv.second, "the words of count " + std::to_string(value)))
        add(word, m, line);
    }
  }

  void loadLandmarks(const YAML::Node& node) {
    if (!node.IsSequence()) fail(node, "'landmarks' must be a list of landmark entries");
    for (const auto& e : node) {
      if (!e.IsMap()) fail(e, "each landmark must be a mapping with name, class, definite, "
                              "appearance, synonyms");
      checkKeys(e, {"name", "class", "definite", "appearance", "synonyms"});
      LandmarkEntry lm;
      lm.name = scalar(required(e, "name", "the canonical name"), "landmark name");
      const std::string cls = scalar(required(e, "class", "the feature class"),
                                     "landmark " + lm.name + ": class");
      const auto feature_class = featureClassFromString(cls);
      if (!feature_class)
        fail(e["class"], "landmark " + lm.name + ": class '" + cls +
                             "' must be one of Shape, Color, Symbol, Texture");
      lm.feature_class = *feature_class;
      required(e, "definite", "true or false");
      lm.definite = boolean(e, "definite");
      lm.appearance_model = scalar(required(e, "appearance", "the appearance model"),
                                   "landmark " + lm.name + ": appearance");
      if (lex_.findLandmark(lm.name)) fail(e["name"], "landmark " + lm.name + " is listed twice");
      Meaning m;
      m.landmark = static_cast<int16_t>(lex_.landmarks_.size());
      lex_.landmarks_.push_back(lm);
      add(lm.name, m, lineOf(e["name"]));
      if (e["synonyms"]) {
        for (const auto& [word, line] : phraseList(e["synonyms"], "synonyms of " + lm.name))
          add(word, m, line);
      }
    }
  }

  void loadCommands(const YAML::Node& node) {
    if (!node.IsMap()) fail(node, "'commands' must map the nine RIL commands to entries");
    std::array<bool, kCommandCount> seen{};
    for (const auto& kv : node) {
      const std::string name = scalar(kv.first, "a command name");
      const auto command = commandFromString(name);
      if (!command)
        fail(kv.first, "unknown command '" + name +
                           "'; expected START, STOP, BE, GO, CROSS, PASS, FOLLOW, ROTATE, TURN");
      seen[static_cast<size_t>(*command)] = true;
      loadCommand(*command, kv.second);
    }
    for (int c = 0; c < kCommandCount; ++c) {
      if (!seen[c]) fail(node, std::string("command ") + toString(static_cast<Command>(c)) +
                                   " is missing from 'commands'");
    }
  }

  void loadCommand(Command command, const YAML::Node& e) {
    const std::string name = toString(command);
    if (!e.IsMap()) fail(e, "command " + name + " must be a mapping");
    checkKeys(e, {"syntax", "action", "opens_segment", "relation", "free_relation", "region",
                  "defaults"});
    CommandSpec& spec = lex_.commands_[static_cast<size_t>(command)];
    spec.command = command;
    const YAML::Node syntax = required(e, "syntax", "the argument list of Table 1");
    spec.syntax = parseSyntax(scalar(syntax, name + ": syntax"), syntax, name);
    spec.syntax_text = "$" + name + "(" + syntax.Scalar() + ")";
    const std::string action = scalar(required(e, "action", "BE_AT, GO, VIEW or CH_ORIENT"),
                                      name + ": action");
    const auto parsed_action = actionFromString(action);
    if (!parsed_action)
      fail(e["action"], name + ": action '" + action + "' must be BE_AT, GO, VIEW or CH_ORIENT");
    spec.action = *parsed_action;
    spec.opens_segment = boolean(e, "opens_segment");
    spec.relation = scalar(required(e, "relation", "the default relation"), name + ": relation");
    spec.free_relation = e["free_relation"] ? scalar(e["free_relation"], name + ": free_relation")
                                            : spec.relation;
    spec.region = scalar(required(e, "region", "the default region"), name + ": region");
    if (const YAML::Node defaults = e["defaults"]) {
      if (!defaults.IsMap()) fail(defaults, name + ": defaults must map slot names to words");
      for (const auto& kv : defaults) {
        const std::string slot_name = scalar(kv.first, name + ": a defaults slot");
        auto slot = std::find_if(spec.syntax.begin(), spec.syntax.end(),
                                 [&](const SlotSpec& s) { return s.name == slot_name; });
        if (slot == spec.syntax.end())
          fail(kv.first, name + ": defaults names slot '" + slot_name +
                             "', which is not in its syntax " + spec.syntax_text);
        slot->default_value = meaningOfWord(scalar(kv.second, name + ": default"), kv.second,
                                            slot->kinds, name + "." + slot_name);
      }
    }
  }

  std::vector<SlotSpec> parseSyntax(const std::string& text, const YAML::Node& node,
                                    const std::string& command) {
    std::vector<SlotSpec> slots;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ',')) {
      item.erase(0, item.find_first_not_of(" \t"));
      item.erase(item.find_last_not_of(" \t") + 1);
      SlotSpec slot;
      if (item.size() >= 2 && item.front() == '[' && item.back() == ']') {
        slot.optional = true;
        item = item.substr(1, item.size() - 2);
      }
      slot.name = item;
      std::stringstream alternatives(item);
      std::string alt;
      while (std::getline(alternatives, alt, '|')) {
        const std::string base = alt.substr(0, alt.find_first_of("0123456789"));
        if (base == "Count") slot.kinds |= kSlotCount;
        else if (base == "Pre") slot.kinds |= kSlotPre;
        else if (base == "Direction") slot.kinds |= kSlotDirection;
        else if (base == "Landmark") slot.kinds |= kSlotLandmark;
        else
          fail(node, command + ": syntax slot '" + alt +
                         "' is not Count, Pre, Direction or Landmark (numbered or not)");
      }
      slots.push_back(slot);
    }
    if (slots.empty()) fail(node, command + ": the syntax has no slots");
    if (slots.size() > kMaxSyntaxSlots)
      fail(node, command + ": the syntax has more than " + std::to_string(kMaxSyntaxSlots) + " slots");
    return slots;
  }

  Meaning meaningOfWord(const std::string& word, const YAML::Node& node, uint8_t kinds,
                        const std::string& what) {
    std::vector<Word> words;
    PositionCursor cursor(word);
    tokenize(word, {0, static_cast<uint32_t>(word.size())}, cursor, words);
    const Meaning* meaning = nullptr;
    if (words.empty() || lex_.match(words, 0, words.size(), &meaning) != words.size() ||
        (meaning->slotKinds() & kinds) == 0)
      fail(node, what + ": default '" + word + "' is not a lexicon word that fits the slot");
    return *meaning;
  }

  Lexicon& lex_;
  std::string file_;
};

Lexicon Lexicon::fromString(std::string_view yaml, const std::string& source_name) {
  Lexicon lexicon;
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw LexiconError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                       "not valid YAML: " + e.msg);
  }
  try {
    LexiconLoader(lexicon, source_name).load(root);
  } catch (const YAML::Exception& e) {
    throw LexiconError(source_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  return lexicon;
}

Lexicon Lexicon::fromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LexiconError(path, 0, "cannot open the lexicon file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return fromString(buffer.str(), path);
}

Lexicon::Lexicon() {
  for (size_t n = 0; n < numerals_.size(); ++n) numerals_[n].count = static_cast<int16_t>(n);
}

std::optional<Command> Lexicon::findCommand(std::string_view word) const {
  return commandFromString(word);
}

void Lexicon::addPhrase(std::string_view phrase, const Meaning& meaning, const std::string& file,
                        int line) {
  std::vector<std::string> words = normalizePhrase(phrase);
  if (meaning.landmark >= 0) {  // "the Karstadt store" is looked up as "karstadt store"
    while (words.size() > 1 && std::find(article_words_.begin(), article_words_.end(),
                                         words.front()) != article_words_.end())
      words.erase(words.begin());
  }
  if (words.empty()) throw LexiconError(file, line, "'" + std::string(phrase) + "' has no words");
  std::vector<Phrase>& bucket = phrases_[words.front()];
  const std::vector<std::string> rest(words.begin() + 1, words.end());
  auto it = std::find_if(bucket.begin(), bucket.end(), [&](const Phrase& p) { return p.rest == rest; });
  if (it == bucket.end()) {
    bucket.push_back({rest, meaning});
    std::stable_sort(bucket.begin(), bucket.end(),
                     [](const Phrase& a, const Phrase& b) { return a.rest.size() > b.rest.size(); });
    return;
  }
  Meaning& m = it->meaning;
  const auto merge = [&](auto& into, auto from, auto none, const char* what) {
    if (from == none) return;
    if (into != none && into != from)
      throw LexiconError(file, line, "'" + std::string(phrase) + "' already has another " + what);
    into = from;
  };
  merge(m.direction, meaning.direction, int16_t{-1}, "direction");
  merge(m.preposition, meaning.preposition, int16_t{-1}, "preposition");
  merge(m.landmark, meaning.landmark, int16_t{-1}, "landmark");
  merge(m.count, meaning.count, int16_t{0}, "count");
  merge(m.verb, meaning.verb, int8_t{-1}, "verb");
  m.weak_verb |= meaning.weak_verb;
  m.continuation |= meaning.continuation;
  m.clause_break |= meaning.clause_break;
  m.until |= meaning.until;
  m.destination |= meaning.destination;
  m.determiner |= meaning.determiner;
}

size_t Lexicon::match(const std::vector<Word>& words, size_t begin, size_t end,
                      const Meaning** meaning) const {
  if (begin >= end || words[begin].punct) return 0;
  const std::string& word = words[begin].norm;
  if (word.size() <= 2 && std::all_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const int value = std::stoi(word);
    if (value == 0) return 0;
    *meaning = &numerals_[value];
    return 1;
  }
  const auto bucket = phrases_.find(word);
  if (bucket == phrases_.end()) return 0;
  for (const Phrase& phrase : bucket->second) {  // longest first
    if (begin + 1 + phrase.rest.size() > end) continue;
    bool same = true;
    for (size_t k = 0; k < phrase.rest.size() && same; ++k)
      same = !words[begin + 1 + k].punct && words[begin + 1 + k].norm == phrase.rest[k];
    if (same) {
      *meaning = &phrase.meaning;
      return 1 + phrase.rest.size();
    }
  }
  return 0;
}

Meaning Lexicon::directionMeaning(int index) const {
  Meaning m;
  m.direction = static_cast<int16_t>(index);
  return m;
}

Meaning Lexicon::prepositionMeaning(int index) const {
  Meaning m;
  m.preposition = static_cast<int16_t>(index);
  return m;
}

Meaning Lexicon::landmarkMeaning(int index) const {
  Meaning m;
  m.landmark = static_cast<int16_t>(index);
  return m;
}

std::optional<int> Lexicon::findLandmark(std::string_view name) const {
  for (size_t i = 0; i < landmarks_.size(); ++i)
    if (landmarks_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Lexicon::findPreposition(std::string_view name) const {
  for (size_t i = 0; i < prepositions_.size(); ++i)
    if (prepositions_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> Lexicon::findDirection(std::string_view name) const {
  for (size_t i = 0; i < directions_.size(); ++i)
    if (directions_[i] == name) return static_cast<int>(i);
  return std::nullopt;
}

}  // namespace ril_interpreter
