# Fine-tuning the thesis PALNet (NYU weights) on Foresight's own scenes with the trainer that
# trains UNet2d: `foresight train --config THIS --data DIR`. DIR must hold depth images
# (`foresight dataset --with-depth`): PALNet's fine TSDF is encoded from them, one frame per
# forward pass (~10 s per training frame on 2 cores, so keep the dataset small).
train:
  model: palnet
  optimizer: adam
  learning_rate: 0.0003
  weight_decay: 0.0
  epochs: 2
  batch_size: 4              # frames per optimiser step (gradients summed over single passes)
  lr_step_epochs: 100
  lr_gamma: 0.3
  empty_weight: 0.3
  frequency_weighting: true
  mirror_augmentation: false # PALNet reads the un-mirrored depth image
  seed: 1
  num_threads: 2
  # The thesis weights are not part of the repository (shared/models/, BSD-3); relative to this
  # file, or pass --init-weights FILE.
  init_weights: ../../../shared/models/palnet_nyu.pt
  log_every_steps: 4
