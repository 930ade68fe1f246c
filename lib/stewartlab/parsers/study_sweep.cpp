#include "stewartlab/parsers/study_sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "stewartlab/error.hpp"
#include "stewartlab/config/key_override.hpp"

namespace stewartlab {
namespace {

// One number of a grid, as written (an integer stays one: some keys take integers only).
struct GridValue {
  double number;
  bool integer;
  std::unique_ptr<toml::node> node() const {
    if (integer) return std::make_unique<toml::value<std::int64_t>>(std::llround(number));
    return std::make_unique<toml::value<double>>(number);
  }
};

struct SweepKey {
  std::string key;                 // as written in [sweep]
  std::vector<std::string> parts;  // its dotted parts
  std::string controller;          // the controller it varies; "": a plant or sensor key (all)
  std::string label;               // its name in variant names
  std::vector<GridValue> values;   // ascending
};

// A variant: a controller and, for each key acting on it, the index of its value.
struct Variant {
  std::string name;
  std::string base;
  std::vector<std::size_t> keys;    // indices into the sweep's keys, in [sweep] order
  std::vector<std::size_t> values;  // the value of each, indices into its grid
  std::size_t plant_point = 0;      // which combination of the plant and sensor keys
};

// The shortest text that reads back as the same double (1000, 0.001, 1e-05).
std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// [sweep]'s keys in the file's order (toml++ keeps them sorted by name), each checked.
std::vector<SweepKey> read_keys(const toml::table& sweep, const std::string& path,
                                const std::vector<std::string>& controllers) {
  std::vector<std::pair<toml::source_position, std::string>> order;
  for (const auto& [key, node] : sweep) order.emplace_back(key.source().begin, key.str());
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SweepKey> keys;
  std::set<std::vector<std::string>> seen;
  for (const auto& [position, text] : order) {
    const std::string where = path + ": [sweep] key '" + text + "'";
    SweepKey k;
    k.key = text;
    k.parts = dotted_key_parts(text, where);
    if (!seen.insert(k.parts).second) throw InputError(where + ": the same key twice");
    const std::string& top = k.parts.front();
    if (top == "controllers") {
      if (k.parts.size() < 3) throw InputError(where + ": expected controllers.NAME.KEY");
      k.controller = k.parts[1];
      if (std::find(controllers.begin(), controllers.end(), k.controller) == controllers.end()) {
        throw InputError(where + ": no controller '" + k.controller +
                         "' in the study (it has: " + joined(controllers) + ")");
      }
      for (std::size_t i = 2; i < k.parts.size(); ++i)
        k.label += (i > 2 ? "." : "") + k.parts[i];
    } else if ((top == "plant" || top == "sensor") && k.parts.size() >= 2) {
      for (std::size_t i = 0; i < k.parts.size(); ++i) k.label += (i ? "." : "") + k.parts[i];
    } else {
      throw InputError(where +
                       ": a sweep varies controller, plant and sensor keys "
                       "(controllers.NAME.KEY, plant.KEY, sensor.KEY); the run, reference and "
                       "uncertainty are the study's for every variant");
    }
    const toml::array* grid = sweep.get(text)->as_array();
    if (!grid || grid->empty()) {
      throw InputError(where + ": must be a non-empty array of numbers, e.g. [1000, 5000]");
    }
    for (const toml::node& item : *grid) {
      GridValue v{};
      if (const auto* i = item.as_integer()) {
        v = {static_cast<double>(i->get()), true};
      } else if (const auto* d = item.as_floating_point()) {
        v = {d->get(), false};
      } else {
        throw InputError(where + ": must hold numbers only, got a non-number");
      }
      if (!std::isfinite(v.number)) {
        throw InputError(where + ": must hold finite numbers, got " + number_text(v.number));
      }
      k.values.push_back(v);
    }
    std::stable_sort(k.values.begin(), k.values.end(),
                     [](const GridValue& a, const GridValue& b) { return a.number < b.number; });
    for (std::size_t i = 1; i < k.values.size(); ++i) {
      if (k.values[i].number == k.values[i - 1].number) {
        throw InputError(where + ": the value " + number_text(k.values[i].number) +
                         " appears twice");
      }
    }
    keys.push_back(std::move(k));
  }
  return keys;
}

// Plant keys that a quantity of [uncertainty], when drawn, replaces in every trial
// (study/trial_sampler.cpp): sweeping one of them would change nothing.
struct ReplacedKey {
  std::vector<std::string> parts;
  Quantity quantity;
};
const ReplacedKey kReplacedKeys[] = {
    {{"plant", "friction"}, Quantity::friction_coeff},
    {{"plant", "leg_mass_scale"}, Quantity::leg_mass_scale},
    {{"plant", "viscous_friction"}, Quantity::viscous_friction},
    {{"plant", "payload", "mass"}, Quantity::payload_mass},
    {{"plant", "disturbance", "magnitude"}, Quantity::pulse_magnitude},
    {{"plant", "disturbance", "start"}, Quantity::pulse_start},
    {{"plant", "disturbance", "end"}, Quantity::pulse_duration},
};

void check_not_drawn(const std::vector<SweepKey>& keys, const UncertaintySpec& uncertainty,
                     const std::string& path) {
  for (const SweepKey& key : keys) {
    for (const ReplacedKey& replaced : kReplacedKeys) {
      const UncertainQuantity& q = uncertainty[replaced.quantity];
      if (key.parts != replaced.parts || !q.given || !q.distribution.varies()) continue;
      const char* name = kQuantities[static_cast<int>(replaced.quantity)].key;
      throw InputError(path + ": [sweep] key '" + key.key + "': [uncertainty] draws " + name +
                       " in every trial, which replaces it; drop uncertainty." + name +
                       " to sweep the plant's value");
    }
  }
}

// The variants in the study's order: each controller in its place, replaced by its grid points
// (lexicographic, first key slowest) when keys act on it.
std::vector<Variant> variants_of(const std::vector<SweepKey>& keys,
                                 const std::vector<std::string>& controllers) {
  std::vector<Variant> out;
  for (const std::string& c : controllers) {
    Variant v;
    v.base = c;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (keys[k].controller.empty() || keys[k].controller == c) v.keys.push_back(k);
    }
    if (v.keys.empty()) {
      v.name = c;
      out.push_back(v);
      continue;
    }
    v.values.assign(v.keys.size(), 0);
    while (true) {
      Variant point = v;
      point.name = c + "[";
      for (std::size_t i = 0; i < v.keys.size(); ++i) {
        const SweepKey& key = keys[v.keys[i]];
        point.name += (i ? "," : "") + key.label + "=" + number_text(key.values[v.values[i]].number);
        if (key.controller.empty()) {
          point.plant_point = point.plant_point * key.values.size() + v.values[i];
        }
      }
      point.name += "]";
      out.push_back(point);
      // The next combination: the last key fastest.
      std::size_t i = v.keys.size();
      while (i > 0 && ++v.values[i - 1] == keys[v.keys[i - 1]].values.size()) v.values[--i] = 0;
      if (i == 0) break;
    }
  }
  return out;
}

// The study table with [controllers] holding `variants` only (each its controller's table with
// its law named and its values set) and, for plant and sensor keys, the values of `point`.
toml::table variant_table(const toml::table& table, const std::vector<SweepKey>& keys,
                          const std::vector<Variant>& variants, const Variant* point,
                          const std::string& path) {
  toml::table out = table;
  toml::table controllers;
  const toml::table& originals = *table["controllers"].as_table();
  for (const Variant& v : variants) {
    toml::table c = *originals.get(v.base)->as_table();
    if (!c.contains("law")) c.insert("law", v.base);  // the variant's name is not a law's
    for (std::size_t i = 0; i < v.keys.size(); ++i) {
      const SweepKey& key = keys[v.keys[i]];
      if (key.controller.empty()) continue;
      const std::vector<std::string> rest(key.parts.begin() + 2, key.parts.end());
      set_key(c, rest, std::move(*key.values[v.values[i]].node()),
              path + ": [sweep] key '" + key.key + "'");
    }
    controllers.insert(v.name, std::move(c));
  }
  out.insert_or_assign("controllers", std::move(controllers));
  if (point) {
    for (std::size_t i = 0; i < point->keys.size(); ++i) {
      const SweepKey& key = keys[point->keys[i]];
      if (!key.controller.empty()) continue;
      set_key(out, key.parts, std::move(*key.values[point->values[i]].node()),
              path + ": [sweep] key '" + key.key + "'");
    }
  }
  return out;
}

std::vector<std::string> names_of(const std::vector<Variant>& variants) {
  std::vector<std::string> names;
  for (const Variant& v : variants) names.push_back(v.name);
  return names;
}

// Reads `table`, an error prefixed with `what` (the sweep's keys that caused it).
LoadedStudy read_or_fail(const StudyTableReader& read, const toml::table& table,
                         const std::vector<std::string>& names, toml::table& config,
                         const std::string& what) {
  try {
    return read(table, names, config);
  } catch (const InputError& err) {
    throw InputError(what + ": " + err.what());
  } catch (const KinematicsError& err) {
    throw InputError(what + ": " + err.what());
  }
}

}  // namespace

std::string swept_controller(const std::string& key, const std::string& where) {
  const auto parts = dotted_key_parts(key, where);
  return parts.size() >= 2 && parts[0] == "controllers" ? parts[1] : "";
}

void apply_sweep(const toml::table& table, const toml::table& sweep, const std::string& path,
                 const StudyTableReader& read, LoadedStudy& base, toml::table& config) {
  std::vector<std::string> controllers;
  for (const ControllerSpec& c : base.spec.controllers) controllers.push_back(c.name);
  const std::vector<SweepKey> keys = read_keys(sweep, path, controllers);
  if (keys.empty()) return;
  check_not_drawn(keys, base.spec.uncertainty, path);
  const std::vector<Variant> variants = variants_of(keys, controllers);

  // Each key's values alone first, so that an error names the key that caused it: a controller
  // key's values as variants of that controller in one read, a plant or sensor key's one by one.
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string what = path + ": [sweep] key '" + keys[k].key + "'";
    toml::table unused;
    std::vector<Variant> alone;
    for (std::size_t i = 0; i < keys[k].values.size(); ++i) {
      Variant v;
      v.base = keys[k].controller.empty() ? controllers.front() : keys[k].controller;
      v.name = v.base + "[" + keys[k].label + "=" + number_text(keys[k].values[i].number) + "]";
      v.keys = {k};
      v.values = {i};
      alone.push_back(v);
    }
    if (!keys[k].controller.empty()) {
      read_or_fail(read, variant_table(table, keys, alone, nullptr, path), names_of(alone), unused,
                   what);
      continue;
    }
    for (const Variant& v : alone) {
      const std::vector<Variant> one = {v};
      read_or_fail(read, variant_table(table, keys, one, &v, path), names_of(one), unused, what);
    }
  }

  // Then every combination: one read per combination of the plant and sensor keys.
  std::map<std::size_t, std::vector<Variant>> by_point;
  for (const Variant& v : variants) by_point[v.plant_point].push_back(v);
  const bool plant_swept = std::any_of(keys.begin(), keys.end(),
                                       [](const SweepKey& k) { return k.controller.empty(); });
  std::map<std::string, ControllerSpec> read_controllers;
  std::map<std::string, toml::table> resolved_controllers;
  std::vector<std::string> warnings;
  std::optional<LoadedStudy> unswept_plant;  // the study as read with every variant, no plant key
  toml::table unswept_config;
  for (auto& [point, group] : by_point) {
    std::string what = path + ": [sweep] keys ";
    for (std::size_t k : group.front().keys) what += "'" + keys[k].key + "' ";
    what += "together (variant " + group.front().name + ")";
    toml::table point_config;
    LoadedStudy read_point =
        read_or_fail(read, variant_table(table, keys, group, &group.front(), path),
                     names_of(group), point_config, what);
    warnings.insert(warnings.end(), read_point.spec.warnings.begin(),
                    read_point.spec.warnings.end());
    for (const auto& [name, node] : *point_config["study"]["controllers"].as_table()) {
      resolved_controllers[std::string(name.str())] = *node.as_table();
    }
    std::shared_ptr<const StudySpec> setting;
    if (plant_swept) {
      auto spec = std::make_shared<StudySpec>(read_point.spec);
      spec->controllers.clear();  // the variants' are in the study; a setting is its plant
      spec->warnings.clear();
      spec->resolved_config.clear();
      setting = spec;
    }
    for (ControllerSpec& c : read_point.spec.controllers) {
      c.setting = setting;
      read_controllers[c.name] = c;
    }
    if (!plant_swept) {
      unswept_plant = std::move(read_point);
      unswept_config = std::move(point_config);
    }
  }
  // Without plant or sensor keys the one read is the study (its plant is the file's).
  if (unswept_plant) {
    base = std::move(*unswept_plant);
    config = std::move(unswept_config);
  }

  base.spec.controllers.clear();
  base.spec.warnings = warnings;
  toml::table resolved;
  for (const Variant& v : variants) {
    ControllerSpec c = read_controllers.at(v.name);
    toml::table entry = resolved_controllers.at(v.name);
    if (!v.keys.empty()) {
      c.base_controller = v.base;
      toml::array key_texts, values;
      for (std::size_t i = 0; i < v.keys.size(); ++i) {
        const SweepKey& key = keys[v.keys[i]];
        c.sweep_keys.push_back(key.key);
        c.sweep_values.push_back(key.values[v.values[i]].number);
        key_texts.push_back(key.key);
        values.push_back(key.values[v.values[i]].number);
      }
      entry.insert_or_assign("base_controller", v.base);
      entry.insert_or_assign("sweep_keys", std::move(key_texts));
      entry.insert_or_assign("sweep_values", std::move(values));
    }
    base.spec.controllers.push_back(std::move(c));
    resolved.insert(v.name, std::move(entry));
  }
  toml::table* study = config["study"].as_table();
  study->insert_or_assign("controllers", std::move(resolved));
  toml::table grids;
  for (const SweepKey& key : keys) {
    toml::array values;
    for (const GridValue& v : key.values) values.push_back(std::move(*v.node()));
    grids.insert(key.key, std::move(values));
  }
  study->insert_or_assign("sweep", std::move(grids));
}

}  // namespace stewartlab
