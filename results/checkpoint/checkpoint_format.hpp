#pragma once
// The version of what a checkpoint's metadata and tensors mean, and reading the scenario a
// checkpoint stores. Format 1: checkpoints written before the option schema (no
// `rlx.format` entry); their tensors are laid out as format 2's, so they load. Format 2: the
// resolved scenario is written by the option schemas (every default in its schema's text).
// Format 3: as format 2, plus "rlx.header_crc32" over the JSON header (core/io/safetensors),
// so an edited stored scenario is refused instead of silently evaluated; format 2 files have
// no header checksum and still load.
#include <string>
#include <vector>

#include "core/io/safetensors.hpp"
#include "core/io/tensor_store.hpp"
#include "scenarios/scenario.hpp"

namespace rlx {

inline constexpr int kCheckpointFormat = 3;
static_assert(kCheckpointFormat >= kFirstFormatWithHeaderCrc);

// Marks `store` as written in kCheckpointFormat.
void stamp_checkpoint_format(TensorStore& store);

// The format `store` was written in (1 when unmarked). Throws CheckpointError naming the
// format for one this rlx cannot read.
int checkpoint_format(const TensorStore& store, const std::string& path);

// The scenario stored in the checkpoint at `path`, with `overrides` applied. Throws
// CheckpointError for a store without one; a stored scenario this version no longer accepts
// gives a ScenarioError that names the checkpoint's format.
Scenario stored_scenario(const TensorStore& store, const std::string& path,
                         const std::vector<std::string>& overrides = {});

// Whether the checkpoint's stored scenario is the scenario written as `scenario_yaml`: the
// same text, or (a checkpoint of an earlier format, whose defaults were spelled otherwise,
// "3e-4" for "0.0003") text that means the same once every option value is canonical.
bool stores_scenario(const TensorStore& store, const std::string& scenario_yaml);

}  // namespace rlx
