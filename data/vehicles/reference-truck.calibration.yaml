# Written by `clutchstudy calibrate`; do not edit by hand.
vehicle_file: reference-truck.yaml
date: '2026-12-17'
method: 'block-wise: linear model (closed form + brentq), profile 1 and thermal blocks
  (scipy.optimize.least_squares, relative residuals), life curve anchors (exact)'
parameters:
  driver.launch_speed:
    value: 1606.87
    unit: rpm
  vehicle.mass:
    value: 51.9023
    unit: t
  driver.modulation_end_travel:
    value: 0.834919
    unit: mm
  engine.governor_droop:
    value: 7.56563
    unit: '%'
  thermal.plate_mass:
    value: 35.4218
    unit: kg
  thermal.plate_conductance:
    value: 26.2952
    unit: W/K
life_curve_anchors_W_per_cm2:
- 1.8983290840561213
- 7.628960446884099
targets:
  linear slip time [s]:
    paper: 1.07
    model: 1.0699992697244933
    residual_percent: -6.82500473582131e-05
  linear specific energy [J/cm2]:
    paper: 85.54
    model: 85.53978739015905
    residual_percent: -0.0002485501998569226
  profile 1 slip time [s]:
    paper: 2.1
    model: 2.1000000566105737
    residual_percent: 2.6957415982004866e-06
  profile 1 specific energy [J/cm2]:
    paper: 113.9
    model: 113.89980160331062
    residual_percent: -0.00017418497751061856
  plate after 10 drive-offs 60 s apart [degC]:
    paper: 139.3
    model: 139.2998785581434
    residual_percent: -8.718008370886744e-05
  plate after 10 drive-offs 15 s apart [degC]:
    paper: 169.8
    model: 169.79982727377495
    residual_percent: -0.00010172333631313606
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
  - engine.governor_droop
  - thermal.plate_mass
  - thermal.plate_conductance
  elasticity:
  - - 0.9999999999999823
    - 1.5671183787654248
    - 0.0
    - 0.0
    - 0.0
    - 0.0
  - - 1.9999999999999902
    - 1.5671183787654381
    - 0.0
    - 0.0
    - 0.0
    - 0.0
  - - 0.4174317421127722
    - 1.8411551462303883
    - -1.2715091724690013
    - -0.038656827471628206
    - 0.0
    - 0.0
  - - 1.5808667890634744
    - 2.1361956589578597
    - -0.9421536532184817
    - -0.10984451605152759
    - 0.0
    - 0.0
  - - 0.521243448454081
    - 0.7051248952199953
    - -0.3105909697516391
    - -0.036206266829881865
    - -0.08352356221908101
    - -0.18623538375298052
  - - 0.5539617237863012
    - 0.7495133517122385
    - -0.33275869907436223
    - -0.038456628253465484
    - -0.26646404805868945
    - -0.07623730593585473
  correlation:
  - - 0.9999999999999999
    - -0.9486832980505103
    - -0.8195142917352395
    - 0.5035712045665136
    - 0.003723171677793455
    - -0.002051035885852801
  - - -0.9486832980505155
    - 1.0
    - 0.8536886308193941
    - -0.4040991827601765
    - -0.003808455303241306
    - 0.0021457153471936157
  - - -0.8195142917352471
    - 0.8536886308194005
    - 1.0
    - -0.7148360085392905
    - 0.028910319012173533
    - 0.03774479966425766
  - - 0.5035712045665129
    - -0.4040991827601761
    - -0.7148360085392906
    - 1.0
    - -0.12686233492482155
    - -0.13876989833198003
  - - 0.00372317167779244
    - -0.00380845530324081
    - 0.02891031901217372
    - -0.1268623349248224
    - 1.0000000000000002
    - -0.5727966191602456
  - - -0.002051035885852097
    - 0.002145715347192891
    - 0.03774479966425634
    - -0.1387698983319786
    - -0.572796619160246
    - 1.0
