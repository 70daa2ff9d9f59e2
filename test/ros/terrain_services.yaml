# terrain_node parameters of the terrain_services rostest: config/ros/terrain.yaml's defaults,
# with a queue that waits for the start-up bed and a quick display.
queue_timeout: 120.0       # s: the bad requests that need the bed wait for the start-up bed
display:
  period: 0.2              # s
