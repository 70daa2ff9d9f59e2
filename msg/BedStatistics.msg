# Statistics of a prepared soil bin (terrain_node ~bed_stats, latched; also in the bed services'
# answers). Frame "bed": floor at z = 0, length along +x from 0, width along y centred on 0. SI units.
std_msgs/Header header
string bed_id                     # name of the bed (its description's file stem, or the loaded file)
string material_file              # the calibrated material the bed was built from
string material_hash              # hash of that file's contents, as stored in a saved bed
float64 length_m
float64 width_m
float64 depth_m                   # of the bin (the grains fill it up to about surface_mean_m)
uint32 particles                  # spheres (each member of a clump counts)
uint32 grains                     # grains: clumps, or spheres in a bed of spheres
float64 porosity                  # 1 - grain volume / bin volume below the mean surface
float64 bulk_density_kg_m3        # grain mass / the same volume
float64 surface_mean_m            # mean of the height map
float64 surface_std_m             # standard deviation of the height map
float64 surface_min_m             # extremes of the height map
float64 surface_max_m
float64 core_porosity             # of the core 2 d50 clear of walls, floor and mean surface
float64 grain_volume_m3           # solid below the mean surface
float64 time_step_s               # the bed's DEM step
uint32 inserted                   # grains rained in (inserted - grains were levelled off)
float64 preparation_wall_s        # wall-clock time of the preparation
float64 preparation_simulated_s   # simulated time the preparation took
float64 simulated_time_s          # the bed world's clock now
string[] warnings                 # e.g. settling or compaction stopped at its max_time
