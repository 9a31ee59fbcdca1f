find_package(Threads REQUIRED)
find_package(Torch REQUIRED)
# Torch's CMake config adds flags for its own consumers; only palnet.cc needs them.
foresight_library(inference
  SOURCES src/ssc_volume.cc src/distance_transform.cc src/ssc_encoder.cc src/ssc_predictor.cc
          src/ssc_evaluation.cc src/scene_completion_model.cc src/palnet.cc
  PUBLIC_DEPS foresight::common foresight::scenes foresight::mapping
  PRIVATE_DEPS Threads::Threads ${TORCH_LIBRARIES})
