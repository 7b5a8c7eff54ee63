// One generated sample on disk: a folder in the scene-directory layout of
// DESIGN §5 plus the labels (docs/data-formats.md, "Generated data sets"):
//
//   rgb.png depth.png instances.png camera.yaml objects.yaml   the rendered scene (without the object)
//   layout.yaml   the whole scene with the object, table frame (re-render, exact collision checks)
//   sample.json   object, ground-truth pose, plans, subsets, instructions, camera, seed, history
//   points.pcd    the 2048 scene points (support frame), `label` = instance id,
//                 one float field `affordance_K` per plan K of sample.json
//   object.pcd    the 512 object surface points (object frame)
//
// The same sample always gives the same bytes.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "gopla/datagen/generation.hpp"

namespace gopla::datagen {

// sample.json's content: sample_to_json plus the job (index, seed, attempt),
// the pipeline's name, the stages' history and the refinement report.
[[nodiscard]] nlohmann::json sample_json(const GeneratedSample& sample, const GenerationJob& job,
                                         const std::string& pipeline);

// Writes every file of the sample into `directory` (created; existing files
// replaced); returns the sample.json it wrote.
nlohmann::json write_sample(const GeneratedSample& sample, const GenerationJob& job,
                            const std::string& pipeline, const std::filesystem::path& directory);

// sample.json of a sample folder. Throws InputError naming the file.
[[nodiscard]] nlohmann::json read_sample_json(const std::filesystem::path& directory);

// The labels of sample.json, typed (sample_from_json): the one reader of the
// format for the trainers, the benchmark and the data-set sheets.
[[nodiscard]] Sample read_sample(const std::filesystem::path& directory);

}  // namespace gopla::datagen
