#pragma once
// Seeded mutations of scene (YAML) and plan (JSON) files for the fuzz tests: the kinds of damage
// a hostile or careless user brings (extreme and non-finite numbers, wrong types, missing,
// repeated and misplaced lines, truncated files, stray syntax). Deterministic for a seed, so a
// failure names a mutant that can be written out again. Used in-process by the unit suite and
// through the program by the end-to-end suite.

#include <nlohmann/json.hpp>

#include <random>
#include <string>
#include <vector>

namespace graspsim::fuzz {

/// Values that have broken readers before: zero, negative, huge, tiny, non-finite, wrong type.
inline const std::vector<std::string>& yamlValues() {
  static const std::vector<std::string> v = {"0", "-1", "1e300", "-1e300", "1e400", "1e-300", ".nan", ".inf", "-.inf", "''",
                                             "[1, 2]", "{a: 1}", "~", "true", "abc", "3.0", "999999999999", "[]", "-0"};
  return v;
}

inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

inline std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/// One mutation of a YAML text.
inline std::string mutateYaml(const std::string& text, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  std::vector<std::string> lines = splitLines(text);
  if (lines.empty()) return text;
  const std::vector<std::string>& values = yamlValues();
  switch (pick(8)) {
    case 0: {  // a scalar value after "key:" replaced
      for (int tries = 0; tries < 20; ++tries) {
        std::string& l = lines[pick(lines.size())];
        const auto colon = l.find(": ");
        if (colon == std::string::npos || l.find('#') < colon) continue;
        l = l.substr(0, colon + 2) + values[pick(values.size())];
        break;
      }
      return joinLines(lines);
    }
    case 1: {  // a number inside a line replaced
      for (int tries = 0; tries < 20; ++tries) {
        std::string& l = lines[pick(lines.size())];
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < l.size(); ++i)
          if ((std::isdigit(static_cast<unsigned char>(l[i])) || l[i] == '-') && (i == 0 || !std::isalnum(static_cast<unsigned char>(l[i - 1])) ))
            starts.push_back(i);
        if (starts.empty()) continue;
        const std::size_t b = starts[pick(starts.size())];
        std::size_t e = b + 1;
        while (e < l.size() && (std::isdigit(static_cast<unsigned char>(l[e])) || l[e] == '.' || l[e] == 'e' || l[e] == '-')) ++e;
        l = l.substr(0, b) + values[pick(values.size())] + l.substr(e);
        break;
      }
      return joinLines(lines);
    }
    case 2:  // a line deleted
      lines.erase(lines.begin() + static_cast<long>(pick(lines.size())));
      return joinLines(lines);
    case 3: {  // a line repeated (duplicate keys)
      const std::size_t i = pick(lines.size());
      lines.insert(lines.begin() + static_cast<long>(i), lines[i]);
      return joinLines(lines);
    }
    case 4:  // truncated
      return text.substr(0, pick(text.size()));
    case 5: {  // stray syntax
      static const std::vector<std::string> junk = {":", "[", "{", "&a ", "*a", "\t", "\"", "- ", "? ", "!!binary ", "%"};
      std::string out = text;
      out.insert(pick(out.size()), junk[pick(junk.size())]);
      return out;
    }
    case 6: {  // two lines swapped
      std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
      return joinLines(lines);
    }
    default: {  // indentation changed
      std::string& l = lines[pick(lines.size())];
      if (pick(2) == 0 && l.rfind("  ", 0) == 0) l = l.substr(2);
      else l = "  " + l;
      return joinLines(lines);
    }
  }
}

/// One mutation of a JSON text (parsed; a random node changed, or the text cut).
inline std::string mutateJson(const std::string& text, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  if (pick(10) == 0) return text.substr(0, pick(text.size()));  // truncated
  if (pick(10) == 0) {  // a number no double holds (JSON writers never produce it, users do)
    const std::size_t at = text.find_first_of("0123456789", pick(text.size()));
    if (at != std::string::npos) return text.substr(0, at) + "1e400" + text.substr(at + 1);
  }
  nlohmann::json root = nlohmann::json::parse(text);
  std::vector<nlohmann::json*> nodes;
  std::vector<std::pair<nlohmann::json*, std::string>> members;  // (object, key)
  std::vector<nlohmann::json*> stack{&root};
  while (!stack.empty()) {
    nlohmann::json* n = stack.back();
    stack.pop_back();
    nodes.push_back(n);
    if (n->is_object())
      for (auto it = n->begin(); it != n->end(); ++it) {
        members.emplace_back(n, it.key());
        stack.push_back(&it.value());
      }
    else if (n->is_array())
      for (auto& c : *n) stack.push_back(&c);
  }
  nlohmann::json& n = *nodes[pick(nodes.size())];
  switch (pick(6)) {
    case 0: {  // a number made extreme
      static const std::vector<double> numbers = {0.0, -1.0, 1e300, -1e300, 1e-300, 3.5, 1e20, -0.0, 1e9};
      n = numbers[pick(numbers.size())];
      break;
    }
    case 1:  // another type
      switch (pick(5)) {
        case 0: n = nullptr; break;
        case 1: n = "x"; break;
        case 2: n = nlohmann::json::array(); break;
        case 3: n = nlohmann::json::object(); break;
        default: n = true; break;
      }
      break;
    case 2:  // an array shortened or emptied, or an element repeated
      if (n.is_array() && !n.empty()) {
        if (pick(2) == 0) n.erase(n.begin() + static_cast<long>(pick(n.size())));
        else n.push_back(n[pick(n.size())]);
      } else {
        n = nlohmann::json::array();
      }
      break;
    case 3:  // a member removed
      if (!members.empty()) {
        auto [object, key] = members[pick(members.size())];
        object->erase(key);
      }
      break;
    case 4:  // a string replaced (joint, hand and scene names)
      if (n.is_string()) {
        static const std::vector<std::string> strings = {"", "left", "right", "Elbow_L", "Elbow_R", "scenes/reference_can.yaml",
                                                         "timeout", "success", "Hip_Pitch"};
        n = strings[pick(strings.size())];
      } else {
        n = "";
      }
      break;
    default:  // a number perturbed a little (a path waypoint off its start or limits)
      if (n.is_number()) n = n.get<double>() + (pick(2) ? 0.5 : -0.5);
      else n = 1e300;
      break;
  }
  return root.dump(1);
}

}  // namespace graspsim::fuzz
