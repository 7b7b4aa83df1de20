#pragma once
// quadsim's whole public API, for `#include <quadsim/quadsim.hpp>` (docs/api.md). The
// layers, bottom to top; each header can also be included alone.

// fields: the field vocabulary every parameter struct describes itself with; ConfigError.
#include "quadsim/fields/config_error.hpp"
#include "quadsim/fields/field_path.hpp"
#include "quadsim/fields/fields.hpp"

// models: airframe, mixer, motor, force model, the analytical models (Eigen only).
#include "quadsim/models/airframe.hpp"
#include "quadsim/models/earth.hpp"
#include "quadsim/models/euler_lagrange.hpp"
#include "quadsim/models/force_model.hpp"
#include "quadsim/models/hover_linear.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/models/motor.hpp"
#include "quadsim/models/newton_euler.hpp"
#include "quadsim/models/quasi_lpv.hpp"
#include "quadsim/models/rigid_body.hpp"
#include "quadsim/models/rk4.hpp"
#include "quadsim/models/sensor_errors.hpp"

// estimation: the error-state EKF (Eigen only).
#include "quadsim/estimation/ekf.hpp"

// controllers: the controller interface, PD cascade, T-S fuzzy, cascaded PID, SE(3), references, metrics.
#include "quadsim/controllers/cascade.hpp"
#include "quadsim/controllers/cascaded_pid.hpp"
#include "quadsim/controllers/filtered_derivative.hpp"
#include "quadsim/controllers/flatness.hpp"
#include "quadsim/controllers/fuzzy.hpp"
#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/controllers/interface.hpp"
#include "quadsim/controllers/metrics.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/controllers/reference.hpp"
#include "quadsim/controllers/se3.hpp"
#include "quadsim/controllers/thrust_vector.hpp"

// world: what is in the world, meshes, geometry, assets, output files.
#include "quadsim/world/assets.hpp"
#include "quadsim/world/geometry.hpp"
#include "quadsim/world/mesh.hpp"
#include "quadsim/world/output_file.hpp"
#include "quadsim/world/scene.hpp"

// engine: the tick (SimModel, SimData), sensors, contacts, observers, inputs, comparison.
#include "quadsim/engine/compare.hpp"
#include "quadsim/engine/contact.hpp"
#include "quadsim/engine/estimator.hpp"
#include "quadsim/engine/input.hpp"
#include "quadsim/engine/observer.hpp"
#include "quadsim/engine/random.hpp"
#include "quadsim/engine/recorder.hpp"
#include "quadsim/engine/sensors.hpp"
#include "quadsim/engine/sim.hpp"

// sitl: flight software in another process, in lockstep (docs/sitl.md).
#include "quadsim/sitl/ardupilot.hpp"
#include "quadsim/sitl/betaflight.hpp"
#include "quadsim/sitl/link.hpp"
#include "quadsim/sitl/packets.hpp"
#include "quadsim/sitl/sockets.hpp"

// render: OSMesa rendering, cameras, MP4 and PNG writers.
#include "quadsim/render/camera.hpp"
#include "quadsim/render/frame_clock.hpp"
#include "quadsim/render/image.hpp"
#include "quadsim/render/mp4_writer.hpp"
#include "quadsim/render/png_writer.hpp"
#include "quadsim/render/render_error.hpp"
#include "quadsim/render/renderer.hpp"
#include "quadsim/render/scene.hpp"

// scenario: scenario files, running them, expectations, outputs.
#include "quadsim/scenario/run/comparison.hpp"
#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/scenario/config/error.hpp"
#include "quadsim/scenario/config/expectations.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/run/monitors.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/batch/shard.hpp"
#include "quadsim/scenario/config/spec.hpp"
#include "quadsim/scenario/batch/suite.hpp"
#include "quadsim/scenario/batch/sweep.hpp"
#include "quadsim/scenario/run/telemetry.hpp"
#include "quadsim/scenario/run/thinned.hpp"
#include "quadsim/scenario/video/video_recorder.hpp"
