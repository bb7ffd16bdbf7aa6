# romeo/SonarSimulator parameters (private namespace). Polaroid-class ring (docs/reference.md, "Sonar ring"; assumptions).
count: 8                         # sonars; sonar i at URDF link sonar_<i>_link, topic sonar/<i>
field_of_view: 0.4363323129985824  # rad (25 deg), full cone angle
range_min: 0.15                  # m; closer echoes are reported as -Inf
range_max: 6.0                   # m; no echo within it is +Inf
rate: 10.0                       # Hz, ring firings per second (all sonars together)
noise_base: 0.01                 # m: sigma = noise_base + noise_fraction * range
noise_fraction: 0.01
cone_rings: 2                    # rays per cone: 1 + 6 + 12 = 19
specular_angle: 1.0471975511965976  # rad (60 deg): echoes from surfaces hit beyond this incidence...
specular_probability: 1.0        # ...are lost with this probability per ray (the ground at grazing incidence)
unknown_space: free              # free | occupied
