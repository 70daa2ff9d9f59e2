# Surface height of the grains on a regular x-y grid (terrain_node ~height_map and
# ~initial_height_map, latched). Cell (i, j) has its centre at
# (origin_x + (i + 0.5) resolution, origin_y + (j + 0.5) resolution) in header.frame_id.
std_msgs/Header header
float64 resolution_m              # cell edge
float64 origin_x_m                # lower corner of cell (0, 0)
float64 origin_y_m
uint32 nx                         # cells along x
uint32 ny                         # cells along y
float32[] heights_m               # nx * ny, index j * nx + i; NaN where a cell holds no grain
float64 mean_m                    # over the finite cells
float64 std_m
