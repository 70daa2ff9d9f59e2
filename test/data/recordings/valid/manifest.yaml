# A small valid set used by test_recordings: one recording of each test type, with series CSVs,
# a bag with topics, uncertainties, and keys the format does not know (kept and reported).
material: synthetic test regolith
source: hand-written fixture for the unit tests
notes: not a real material            # unknown top-level key: kept, reported
recordings:
  - id: aor-funnel
    test: angle_of_repose
    conditions: {gravity_m_s2: 9.81, method: funnel, particle_diameter_m: 0.001,
                 funnel_outlet_diameter_m: 0.01, plate_diameter_m: 0.1, mass_kg: 0.25}
    measured: {angle_of_repose_deg: 36.5, angle_of_repose_deg_std: 0.8}
    series: aor-profile.csv
  - id: triax-10k
    test: triaxial
    conditions:
      confining_stress_pa: 10000
      gravity_m_s2: 9.81
      porosity: 0.4
      temperature_k: 293          # unknown condition: kept, reported
      particle_diameter_m: 0.004  # the optional conditions of FORMAT.md: no warning
      sample_shape: cuboid
      lateral_boundary: rigid_platens
    measured:
      peak_deviatoric_stress_pa: 65000
      peak_deviatoric_stress_pa_std: 2500
      axial_strain_at_peak: 0.012
    series: triax-10k.csv
    operator: lab B               # unknown recording key: kept, reported
  - id: wheel-slip-20
    test: single_wheel
    conditions: {gravity_m_s2: 1.62, normal_load_n: 25, slip: 0.2, wheel_radius_m: 0.1,
                 wheel_width_m: 0.05, grouser_count: 12, grouser_height_m: 0.005}
    series: wheel-slip-20.csv
    bag: wheel-slip-20.bag
    topics: {sinkage_m: /wheel/sinkage, drawbar_pull_n: /wheel/drawbar_pull}
