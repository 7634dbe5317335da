// The registry of the fields a run publishes: every one, once, in the order the outputs list
// them. Each model declares its fields beside itself (simulation/field_descriptor.h); this
// list is the one place that says a run publishes them. Everything a user sees of a field is
// derived from here: the recorder's columns and so elements.csv's columns and the VTK arrays
// (output/run_directory.h), sensors.csv's columns, and the modes `urbanray render` and
// `urbanray view` offer with their labels, units and colour maps (render/render_mode.h).
//
// A new model with a new field: the model's file (with its FieldDescriptor, registered in the
// state at setup), its line in the run (run.cpp), the field's line here.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "simulation/field_descriptor.h"

namespace urbanray::pipeline {

// Every published field, in output order: the per-element fields, then the sensors'.
std::span<const simulation::FieldDescriptor* const> run_fields();

// The registry's fields of one scope, in registry order.
std::vector<const simulation::FieldDescriptor*> run_fields(simulation::FieldScope scope);

// The per-element fields that change every step, in registry order: the columns of
// elements.csv and the arrays of each step's .vtp.
std::vector<const simulation::FieldDescriptor*> recorded_run_fields();

// The per-element field of that mode name (FieldDescriptor::mode), if any.
const simulation::FieldDescriptor* run_field_of_mode(std::string_view mode);

// Whether the descriptor is one of the registry's.
bool is_run_field(const simulation::FieldDescriptor& field);

}  // namespace urbanray::pipeline
