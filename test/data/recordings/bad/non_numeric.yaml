material: test
source: fixture
recordings:
  - id: triax-a
    test: triaxial
    conditions:
      confining_stress_pa: 6.25 kPa
      gravity_m_s2: 9.81
    measured: {peak_deviatoric_stress_pa: 40100}
