material: test
source: fixture
recordings:
  - id: shear-1
    test: ring_shear
    conditions: {gravity_m_s2: 9.81}
    measured: {peak_shear_stress_pa: 12000}
