// Work units and their outputs as JSON (nlohmann), for handing a unit to a
// worker process and for the journal of finished units
// (harness/executor.hpp). Every field is kept and every double reads back
// bit for bit (harness/json_numbers.hpp); an absent optional is an absent
// key; traits by their ids. from_json throws nlohmann::json::exception on a
// missing key or a wrong type, and tb::Error (Input) on an unknown trait or
// a value that is not a number.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "harness/executor.hpp"
#include "harness/pipeline.hpp"

namespace tb {

void to_json(nlohmann::json& j, const ResultRow& row);
void from_json(const nlohmann::json& j, ResultRow& row);

void to_json(nlohmann::json& j, const MethodUnit& unit);
void from_json(const nlohmann::json& j, MethodUnit& unit);
void to_json(nlohmann::json& j, const MethodUnitOutput& output);
void from_json(const nlohmann::json& j, MethodUnitOutput& output);

void to_json(nlohmann::json& j, const StageReport& report);
void from_json(const nlohmann::json& j, StageReport& report);
void to_json(nlohmann::json& j, const StageRecord& record);
void from_json(const nlohmann::json& j, StageRecord& record);
void to_json(nlohmann::json& j, const OrganMatch& match);
void from_json(const nlohmann::json& j, OrganMatch& match);
void to_json(nlohmann::json& j, const SegmentationScore& score);
void from_json(const nlohmann::json& j, SegmentationScore& score);
void to_json(nlohmann::json& j, const PlantRecord& record);
void from_json(const nlohmann::json& j, PlantRecord& record);

void to_json(nlohmann::json& j, const PlantUnit& unit);
void from_json(const nlohmann::json& j, PlantUnit& unit);
void to_json(nlohmann::json& j, const PlantUnitOutput& output);
void from_json(const nlohmann::json& j, PlantUnitOutput& output);

}  // namespace tb
