# Written by `clutchstudy calibrate`; do not edit by hand.
vehicle_file: reference-truck.yaml
date: '2026-12-12'
method: 'block-wise: linear model (closed form + brentq), profile 1 and thermal blocks
  (scipy.optimize.least_squares, relative residuals), life curve anchors (exact)'
parameters:
  driver.launch_speed:
    value: 1606.87
    unit: rpm
  vehicle.mass:
    value: 52.0527
    unit: t
  driver.modulation_end_travel:
    value: 0.902303
    unit: mm
  engine.inertia:
    value: 3.43047
    unit: kg*m^2
  thermal.plate_mass:
    value: 36.5051
    unit: kg
  thermal.plate_conductance:
    value: 25.9428
    unit: W/K
life_curve_anchors_W_per_cm2:
- 1.8983109128498206
- 7.7728065770324495
targets:
  linear slip time [s]:
    paper: 1.07
    model: 1.0699981307210626
    residual_percent: -0.0001746989661136819
  linear specific energy [J/cm2]:
    paper: 85.54
    model: 85.53969633391812
    residual_percent: -0.00035499892669008256
  profile 1 slip time [s]:
    paper: 2.1
    model: 2.099991745206494
    residual_percent: -0.00039308540505140447
  profile 1 specific energy [J/cm2]:
    paper: 113.9
    model: 113.89856046156366
    residual_percent: -0.001263861664920038
  plate after 10 drive-offs 60 s apart [degC]:
    paper: 139.3
    model: 139.29939522328306
    residual_percent: -0.0004341541399531962
  plate after 10 drive-offs 15 s apart [degC]:
    paper: 169.8
    model: 169.79943255928703
    residual_percent: -0.0003341818097670995
  life 10 x 60 s [h]:
    paper: 53.9
    model: 53.900000000000034
    residual_percent: 6.591305526531542e-14
  life 10 x 15 s [h]:
    paper: 0.23875
    model: 0.2387499999999999
    residual_percent: -3.48761159568112e-14
sensitivity:
  targets:
  - linear slip time [s]
  - linear specific energy [J/cm2]
  - profile 1 slip time [s]
  - profile 1 specific energy [J/cm2]
  - plate after 10 drive-offs 60 s apart [degC]
  - plate after 10 drive-offs 15 s apart [degC]
  parameters:
  - driver.launch_speed
  - vehicle.mass
  - driver.modulation_end_travel
  - engine.inertia
  - thermal.plate_mass
  - thermal.plate_conductance
  elasticity:
  - - 0.9999999999999882
    - 1.5745049101081547
    - 0.0
    - 0.0
    - 0.0
    - 0.0
  - - 1.9999999999999902
    - 1.5745049101081658
    - 0.0
    - 0.0
    - 0.0
    - 0.0
  - - 0.0
    - 1.9955565240455506
    - -8.08137299000215
    - 0.33486063524807375
    - 0.0
    - 0.0
  - - 0.0021191394770346027
    - 2.4035598610865816
    - -8.093233221971783
    - 0.3812185731682788
    - 0.0
    - 0.0
  - - 0.0006866796103910195
    - 0.780136388627346
    - -2.6243859104661764
    - 0.12374414013106623
    - -0.08560733995507418
    - -0.181345691713037
  - - 0.0007533785210432821
    - 0.9020338288708699
    - -2.971324335448696
    - 0.13816985008290514
    - -0.291840364466291
    - -0.07815746581333825
  correlation:
  - - 1.0
    - -0.9486832980505162
    - 0.11431554743265716
    - 0.35552520666773774
    - -0.04321985188848462
    - 0.013558236270394416
  - - -0.948683298050515
    - 1.0
    - -0.12070612229696419
    - -0.3749634001939006
    - 0.04556591057654683
    - -0.01429489959388909
  - - 0.11431554743269703
    - -0.12070612229700638
    - 1.0000000000000002
    - 0.9636426867367618
    - 0.0781583882603734
    - 0.15328458938210815
  - - 0.3555252066677752
    - -0.37496340019394053
    - 0.9636426867367512
    - 1.0
    - 0.06982592066549968
    - 0.15570310195063577
  - - -0.043219851888481396
    - 0.04556591057654362
    - 0.07815838826037406
    - 0.06982592066550114
    - 1.0000000000000002
    - -0.5775910048059605
  - - 0.013558236270401937
    - -0.014294899593896923
    - 0.1532845893821117
    - 0.15570310195064108
    - -0.5775910048059605
    - 1.0000000000000002
