# Approach 'conservative' (thesis Table 3.1) with the ssc gain set; every other key as config/default.yaml.
# Needs the thesis PALNet weights next to the clone (../shared/models, BSD-3, ETHZ ASL).
approach: conservative
planner:
  gain:
    set: ssc
ssc:
  model: palnet
  weights: ../../../shared/models/palnet_nyu.pt
