material: concealed test material
source: synthetic laboratory (triaxial rig), 4 confining stresses
recordings:
  - id: triax-1
    test: triaxial
    conditions: {confining_stress_pa: 5000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 10189.17214635667, peak_deviatoric_stress_pa_std: 305.6751643907001, residual_deviatoric_stress_pa: 9286.866515507449, residual_deviatoric_stress_pa_std: 278.60599546522343, axial_strain_at_peak: 0.03600630858579232, axial_strain_at_peak_std: 0.001}
    series: triax-1.csv
  - id: triax-2
    test: triaxial
    conditions: {confining_stress_pa: 10000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 19031.766381744343, peak_deviatoric_stress_pa_std: 570.9529914523303, residual_deviatoric_stress_pa: 17283.283792753704, residual_deviatoric_stress_pa_std: 518.4985137826111, axial_strain_at_peak: 0.050878314042399356, axial_strain_at_peak_std: 0.001}
    series: triax-2.csv
  - id: triax-3
    test: triaxial
    conditions: {confining_stress_pa: 20000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 30718.117120446386, peak_deviatoric_stress_pa_std: 921.5435136133916, residual_deviatoric_stress_pa: 30413.243997817342, residual_deviatoric_stress_pa_std: 912.3973199345203, axial_strain_at_peak: 0.049843511470465056, axial_strain_at_peak_std: 0.001}
    series: triax-3.csv
  - id: triax-4
    test: triaxial
    conditions: {confining_stress_pa: 40000, gravity_m_s2: 9.81, sample_height_m: 0.06, sample_diameter_m: 0.03, porosity: 0.42, particle_diameter_m: 0.005}
    measured: {peak_deviatoric_stress_pa: 55359.60316567351, peak_deviatoric_stress_pa_std: 1660.788094970205, residual_deviatoric_stress_pa: 51752.23396522624, residual_deviatoric_stress_pa_std: 1552.567018956787, axial_strain_at_peak: 0.05021741285242996, axial_strain_at_peak_std: 0.001}
    series: triax-4.csv

