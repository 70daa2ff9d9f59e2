material: test
source: fixture
recordings:
  - id: aor
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81}
    measured: {angle_of_repose_deg: 40.9}
    series: no-such-file.csv
