# Approach 'conventional' (thesis Table 3.1) with the conventional gain set; every other key as config/default.yaml.
approach: conventional
planner:
  gain:
    set: conventional
