# Height map of the grain surface (frame bed, z up): height_map.pgm, grey 1..255 from z_black to
# z_white, 0 where no grain covers the cell; the image's top row is the largest y.
image: height_map.pgm
resolution: 0.003   # m per cell
origin: [0, -0.07]   # m, lower corner of cell (0, 0)
size: [47, 47]   # cells along x, y
z_black: 0.04740960896015167   # m, grey 1
z_white: 0.061658985912799835   # m, grey 255
