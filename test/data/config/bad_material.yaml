# A material file with an out-of-range value, for the error-location test.
name: soft
density: 1500
youngs_modulus: -3.0e6
