// The parser's key table (dqanim/scene/scene_keys.hpp, scene/src/scene_keys.cpp) and
// docs/scene.schema.json name the same keys for every object of a scene file, both ways.
//
// A row named N is the schema's root for "scene" and `$defs/N` otherwise. The keys of a schema
// object are its "properties" and those of the schemas it takes in whole by "$ref" or "allOf"
// (a mixin such as `$defs/pose_fields`); conditional parts (if/then/else, oneOf, anyOf, not,
// dependentSchemas) only constrain. Checked:
//   1. every row's keys are the keys of its schema object, and the reverse;
//   2. every row's schema object is closed (additionalProperties or unevaluatedProperties false),
//      so the schema refuses the keys the parser refuses;
//   3. every closed object anywhere in the schema is a row's object (none escapes check 1);
//   4. the properties an open part of the schema names (a mixin, a dispatcher on "type", a
//      condition) are keys of some row;
//   5. the parser (scene_parser.cpp, parse_*.cpp) names every key of the table (a key it never
//      reads would be ignored).
// Each mismatch is one message naming the key, the object and the side it is missing from.
#include "dqanim/scene/scene_keys.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace dqanim::scene {
namespace {

using json = nlohmann::json;

const char* const kTable = "scene/src/scene_keys.cpp";
const char* const kSchema = "docs/scene.schema.json";

json loadSchema() {
  std::ifstream in(DQANIM_SCENE_SCHEMA);
  EXPECT_TRUE(in) << "cannot open " << DQANIM_SCENE_SCHEMA;
  return json::parse(in);
}

// Where a row's object lives in the schema, as a JSON pointer.
std::string schemaPointer(std::string_view name) {
  return name == "scene" ? std::string() : "/$defs/" + std::string(name);
}

bool isClosed(const json& s) {
  return s.is_object() &&
         ((s.contains("additionalProperties") && s["additionalProperties"] == false) ||
          (s.contains("unevaluatedProperties") && s["unevaluatedProperties"] == false));
}

// The schema a local "$ref" ("#/$defs/x") points to; nullptr when it points nowhere.
const json* resolve(const json& root, const std::string& ref) {
  if (ref.empty() || ref[0] != '#') return nullptr;
  const json::json_pointer pointer(ref.substr(1));
  return root.contains(pointer) ? &root.at(pointer) : nullptr;
}

// The keys `object` defines: its properties and those of what it takes in by "$ref" and "allOf".
void collectKeys(const json& root, const json& object, std::set<std::string>& keys, int depth = 0) {
  if (!object.is_object() || depth > 16) return;
  if (object.contains("properties")) {
    for (const auto& [key, value] : object["properties"].items()) keys.insert(key);
  }
  if (object.contains("$ref")) {
    if (const json* target = resolve(root, object["$ref"].get<std::string>())) {
      collectKeys(root, *target, keys, depth + 1);
    }
  }
  if (object.contains("allOf")) {
    for (const json& part : object["allOf"]) collectKeys(root, part, keys, depth + 1);
  }
}

// Calls visit(subschema, pointer) for the schema and every subschema in it.
template <typename Visit>
void walkSchemas(const json& s, const std::string& pointer, const Visit& visit) {
  if (!s.is_object()) return;
  visit(s, pointer);
  static const std::set<std::string> kMaps = {"properties", "$defs", "dependentSchemas",
                                              "patternProperties"};
  static const std::set<std::string> kLists = {"allOf", "anyOf", "oneOf", "prefixItems"};
  static const std::set<std::string> kSingle = {"items",
                                                "not",
                                                "if",
                                                "then",
                                                "else",
                                                "contains",
                                                "additionalProperties",
                                                "unevaluatedProperties",
                                                "unevaluatedItems",
                                                "propertyNames"};
  for (const auto& [key, value] : s.items()) {
    const std::string here = pointer + "/" + key;
    if (kMaps.count(key) && value.is_object()) {
      for (const auto& [name, child] : value.items()) walkSchemas(child, here + "/" + name, visit);
    } else if (kLists.count(key) && value.is_array()) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        walkSchemas(value[i], here + "/" + std::to_string(i), visit);
      }
    } else if (kSingle.count(key)) {
      walkSchemas(value, here, visit);
    }
  }
}

// Checks 1 and 2: each row against its schema object.
void compareRows(const json& schema, const std::vector<SceneKeySet>& rows,
                 std::vector<std::string>& out) {
  for (const SceneKeySet& row : rows) {
    const std::string name(row.name);
    const std::string where = std::string(kSchema) + " (" +
                              (name == "scene" ? std::string("its root") : "$defs/" + name) + ")";
    const json::json_pointer pointer(schemaPointer(name));
    if (!schema.contains(pointer)) {
      out.push_back("object '" + name + "' of " + kTable + " has no object in " + where);
      continue;
    }
    const json& object = schema.at(pointer);
    std::set<std::string> schema_keys;
    collectKeys(schema, object, schema_keys);
    const std::set<std::string> table_keys(row.keys.begin(), row.keys.end());
    for (const std::string& key : table_keys) {
      if (!schema_keys.count(key)) {
        out.push_back("key '" + key + "' of '" + name + "' is in " + kTable + " but not in " +
                      where);
      }
    }
    for (const std::string& key : schema_keys) {
      if (!table_keys.count(key)) {
        out.push_back("key '" + key + "' of '" + name + "' is in " + where + " but not in " +
                      kTable);
      }
    }
    if (!isClosed(object)) {
      out.push_back(where +
                    " is not closed: give it \"additionalProperties\": false (or "
                    "\"unevaluatedProperties\": false when it takes in a $ref)");
    }
  }
}

// Checks 3 and 4: the schema's other objects.
void checkOtherObjects(const json& schema, const std::vector<SceneKeySet>& rows,
                       std::vector<std::string>& out) {
  std::set<std::string> row_pointers;
  std::set<std::string> all_keys;
  for (const SceneKeySet& row : rows) {
    row_pointers.insert(schemaPointer(row.name));
    all_keys.insert(row.keys.begin(), row.keys.end());
  }
  walkSchemas(schema, "", [&](const json& s, const std::string& pointer) {
    if (isClosed(s)) {
      if (!row_pointers.count(pointer)) {
        out.push_back(std::string(kSchema) + " " + (pointer.empty() ? "/" : pointer) +
                      " is a closed object without a row in " + kTable +
                      " (name it $defs/<row name> and add the row)");
      }
      return;
    }
    if (!s.contains("properties") || !s["properties"].is_object()) return;
    for (const auto& [key, value] : s["properties"].items()) {
      if (!all_keys.count(key)) {
        out.push_back("key '" + key + "' of " + kSchema + " " + pointer + " is in no object of " +
                      kTable);
      }
    }
  });
}

std::vector<std::string> keyMismatches(const json& schema, const std::vector<SceneKeySet>& rows) {
  std::vector<std::string> out;
  compareRows(schema, rows, out);
  checkOtherObjects(schema, rows, out);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

TEST(SceneKeys, TheTableHasOneRowPerObjectInOrderWithDistinctNamesAndKeys) {
  const std::vector<SceneKeySet>& rows = sceneKeySets();
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(SceneObject::kRobotLink) + 1);
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(rows[i].object), i) << rows[i].name;
    EXPECT_TRUE(names.insert(rows[i].name).second) << "row name twice: " << rows[i].name;
    const std::set<std::string> keys(rows[i].keys.begin(), rows[i].keys.end());
    EXPECT_EQ(keys.size(), rows[i].keys.size()) << "a key twice in row " << rows[i].name;
    EXPECT_EQ(&sceneKeys(rows[i].object), &rows[i].keys);
  }
}

TEST(SceneKeys, TheSchemaAndTheParserAgreeOnEveryObjectsKeys) {
  const std::vector<std::string> mismatches = keyMismatches(loadSchema(), sceneKeySets());
  EXPECT_TRUE(mismatches.empty()) << joined(mismatches);
}

// A key in the table that the parser never names would be accepted and silently ignored.
TEST(SceneKeys, TheParserReadsEveryKeyOfTheTable) {
  // The parser's sources: scene_parser.cpp and one parse_<object>.cpp per kind of object.
  std::string source;
  for (const auto& entry : std::filesystem::directory_iterator(DQANIM_SCENE_SOURCE_DIR)) {
    const std::string file = entry.path().filename().string();
    if (file != "scene_parser.cpp" && file.rfind("parse_", 0) != 0) continue;
    std::ifstream in(entry.path());
    ASSERT_TRUE(in) << "cannot open " << entry.path();
    source.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_FALSE(source.empty()) << "no parser sources in " << DQANIM_SCENE_SOURCE_DIR;
  for (const SceneKeySet& row : sceneKeySets()) {
    for (const std::string& key : row.keys) {
      EXPECT_NE(source.find('"' + key + '"'), std::string::npos)
          << "key '" << key << "' of '" << row.name << "' is in " << kTable
          << " but the parser (scene/src/scene_parser.cpp, parse_*.cpp) never reads it";
    }
  }
}

// The check can fail, both ways: a key only in the schema, a key only in the table.
TEST(SceneKeys, AKeyOnlyInTheSchemaIsNamed) {
  json schema = loadSchema();
  schema["$defs"]["camera"]["properties"]["zoom"] = {{"type", "number"}};
  schema["$defs"]["pose_fields"]["properties"]["scale"] = {{"type", "number"}};
  const std::vector<std::string> mismatches = keyMismatches(schema, sceneKeySets());
  const std::string text = joined(mismatches);
  EXPECT_NE(text.find("key 'zoom' of 'camera' is in docs/scene.schema.json ($defs/camera) but not "
                      "in scene/src/scene_keys.cpp"),
            std::string::npos)
      << text;
  // A mixin's key reaches every object that takes the mixin in.
  for (const char* object : {"pose", "motion_static", "key"}) {
    EXPECT_NE(text.find("key 'scale' of '" + std::string(object) + "' is in"), std::string::npos)
        << text;
  }
}

TEST(SceneKeys, AKeyOnlyInTheTableIsNamed) {
  std::vector<SceneKeySet> rows = sceneKeySets();
  rows[static_cast<std::size_t>(SceneObject::kCamera)].keys.push_back("zoom");
  rows[static_cast<std::size_t>(SceneObject::kScene)].keys.push_back("caption");
  const std::string text = joined(keyMismatches(loadSchema(), rows));
  EXPECT_NE(text.find("key 'zoom' of 'camera' is in scene/src/scene_keys.cpp but not in "
                      "docs/scene.schema.json ($defs/camera)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("key 'caption' of 'scene' is in scene/src/scene_keys.cpp but not in "
                      "docs/scene.schema.json (its root)"),
            std::string::npos)
      << text;
}

TEST(SceneKeys, ObjectsOutsideTheTableAndOpenRowsAreNamed) {
  json schema = loadSchema();
  // A new closed object without a row, a row's object left open, a stray key in a condition.
  schema["$defs"]["caption"] = {{"type", "object"},
                                {"properties", {{"text", {{"type", "string"}}}}},
                                {"additionalProperties", false}};
  schema["$defs"]["time"].erase("additionalProperties");
  schema["$defs"]["motion"]["properties"]["speed"] = {{"type", "number"}};
  const std::string text = joined(keyMismatches(schema, sceneKeySets()));
  EXPECT_NE(text.find("docs/scene.schema.json /$defs/caption is a closed object without a row"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("docs/scene.schema.json ($defs/time) is not closed"), std::string::npos)
      << text;
  EXPECT_NE(text.find("key 'speed' of docs/scene.schema.json /$defs/motion is in no object"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace dqanim::scene
