find_package(nlohmann_json 3 REQUIRED)
# Studies: fusion study (scripted tour), camera paths, eval-ssc, dataset generation, training runs.
foresight_library(studies
  SOURCES src/scripted_tour.cc src/camera_paths.cc src/fusion_study.cc src/ssc_eval.cc
          src/ssc_dataset_gen.cc src/train_config.cc
  PUBLIC_DEPS foresight::pipeline
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
