# Training of the shipped UNet2d (models/unet2d.pt): `foresight train --config THIS --data DIR`.
train:
  width: 32                  # channels of the full-resolution layers
  optimizer: adam            # adam | sgd
  learning_rate: 0.002
  momentum: 0.9              # sgd only
  weight_decay: 0.0001
  epochs: 16
  batch_size: 8
  lr_step_epochs: 6          # the rate is multiplied by lr_gamma every this many epochs
  lr_gamma: 0.3
  empty_weight: 0.3          # cross-entropy weight of the empty class
  frequency_weighting: true  # object classes: sqrt(median / frequency), clipped to [0.5, 4]
  mirror_augmentation: true  # mirror samples along the lateral axis with probability 1/2
  seed: 1
  num_threads: 2
  init_weights: ""           # start from these UNet2d weights (relative to this file)
  log_every_steps: 50
