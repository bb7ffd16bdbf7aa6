# romeo/PathRecorder parameters (private namespace of the nodelet): display support for rviz.
# The GPS datum (datum_lat, datum_lon, datum_alt) comes from config/gps.yaml, loaded alongside.
max_poses: 1000        # poses kept per path (>= 2); the oldest are dropped first
min_spacing: 0.25      # m between stored poses; the newest pose is always the path's end
gps_min_spacing: 1.0   # m between stored GPS fixes (a standing vehicle's noisy fixes would tangle)
publish_rate: 2.0      # Hz, while someone subscribes
