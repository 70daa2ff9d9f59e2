reason: distance
simulated_time_s: 2.929614385
drive_start_s: 0.301577951
travelled_m: 0.3001106715205474
speed_m_s: 0.15
wall_s: 658.9854347705841
