material: test
source: fixture
recordings:
  - id: aor
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81}
    series: csv_row.csv
