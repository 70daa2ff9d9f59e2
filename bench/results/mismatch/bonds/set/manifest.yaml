material: concealed test material
source: synthetic laboratory (triaxial rig), 4 confining stresses
recordings:
  - id: triax-1
    test: triaxial
    conditions: {confining_stress_pa: 5000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 9453.005192082735, peak_deviatoric_stress_pa_std: 283.590155762482, residual_deviatoric_stress_pa: 8151.383086023671, residual_deviatoric_stress_pa_std: 244.54149258071013, axial_strain_at_peak: 0.011035469344747365, axial_strain_at_peak_std: 0.001}
    series: triax-1.csv
  - id: triax-2
    test: triaxial
    conditions: {confining_stress_pa: 10000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 17902.552690063494, peak_deviatoric_stress_pa_std: 537.0765807019048, residual_deviatoric_stress_pa: 16539.340612482607, residual_deviatoric_stress_pa_std: 496.1802183744782, axial_strain_at_peak: 0.04989676754348108, axial_strain_at_peak_std: 0.001}
    series: triax-2.csv
  - id: triax-3
    test: triaxial
    conditions: {confining_stress_pa: 20000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 32228.121183928695, peak_deviatoric_stress_pa_std: 966.8436355178608, residual_deviatoric_stress_pa: 31734.519656306173, residual_deviatoric_stress_pa_std: 952.0355896891851, axial_strain_at_peak: 0.04990623060953757, axial_strain_at_peak_std: 0.001}
    series: triax-3.csv
  - id: triax-4
    test: triaxial
    conditions: {confining_stress_pa: 40000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 60474.16502697825, peak_deviatoric_stress_pa_std: 1814.2249508093473, residual_deviatoric_stress_pa: 54908.30551597361, residual_deviatoric_stress_pa_std: 1647.2491654792082, axial_strain_at_peak: 0.05020668937145034, axial_strain_at_peak_std: 0.001}
    series: triax-4.csv

