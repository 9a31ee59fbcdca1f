# Approach 'cautiously_optimistic' (thesis Table 3.1) with the ssc gain set; every other key as config/default.yaml.
# Scene completion by the shipped UNet2d (models/unet2d_v2.pt, see models/README.md); for the thesis
# PALNet set model: palnet and weights: its file (../shared/models/palnet_nyu.pt next to a clone).
approach: cautiously_optimistic
planner:
  gain:
    set: ssc
ssc:
  model: unet2d
  weights: ../../models/unet2d_v2.pt
  num_threads: 1                   # UNet2d is faster on one libtorch thread here (models/README.md)
