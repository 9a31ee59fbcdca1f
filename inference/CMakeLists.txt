find_package(Threads REQUIRED)
find_package(Torch REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# libtorch is included only by palnet.cc, unet2d.cc and ssc_training.cc (PLATFORM.md pitfall 4).
foresight_library(inference
  SOURCES src/ssc_volume.cc src/distance_transform.cc src/ssc_encoder.cc src/ssc_grid_encoder.cc
          src/ssc_predictor.cc src/ssc_evaluation.cc src/ssc_dataset.cc
          src/scene_completion_model.cc src/weight_archive.cc src/palnet.cc src/unet2d.cc src/ssc_training.cc
  PUBLIC_DEPS foresight::common foresight::scenes foresight::mapping
  PRIVATE_DEPS Threads::Threads ${TORCH_LIBRARIES} ZLIB::ZLIB nlohmann_json::nlohmann_json)
