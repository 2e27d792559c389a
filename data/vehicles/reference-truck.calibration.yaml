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
    value: 26.2954
    unit: W/K
life_curve_anchors_W_per_cm2:
- 1.8983388773190346
- 7.628980919514599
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
    model: 2.1000001348428223
    residual_percent: 6.421086773400475e-06
  profile 1 specific energy [J/cm2]:
    paper: 113.9
    model: 113.89980472117826
    residual_percent: -0.00017144760469658618
  plate after 10 drive-offs 60 s apart [degC]:
    paper: 139.3
    model: 139.29991077809473
    residual_percent: -6.40501832622941e-05
  plate after 10 drive-offs 15 s apart [degC]:
    paper: 169.8
    model: 169.7998741939669
    residual_percent: -7.409071443526238e-05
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
  - - 0.41743635650924715
    - 1.8411592660421905
    - -1.271510526080676
    - -0.038677864622730145
    - 0.0
    - 0.0
  - - 1.5808701659015365
    - 2.136198700385457
    - -0.9421546528287272
    - -0.10985997568489235
    - 0.0
    - 0.0
  - - 0.5214287835224914
    - 0.7050969909170925
    - -0.31064093057041725
    - -0.03605807139947266
    - -0.08352336439929789
    - -0.18623581613872692
  - - 0.5540406799272585
    - 0.7494772630787682
    - -0.332806724965653
    - -0.038377225117291115
    - -0.26646294547429455
    - -0.07623808621832825
  correlation:
  - - 1.0
    - -0.9486832980505107
    - -0.8195024507033575
    - 0.5035711804530185
    - 0.003987882352477028
    - -0.0006631691730566388
  - - -0.9486832980505161
    - 0.9999999999999998
    - 0.8536595681558622
    - -0.4040991591609512
    - -0.004039752823462677
    - 0.0009820021632009227
  - - -0.8195024507033672
    - 0.8536595681558704
    - 1.0
    - -0.7149046454399515
    - 0.028577735121213605
    - 0.035950329852161345
  - - 0.5035711804530212
    - -0.4040991591609539
    - -0.7149046454399531
    - 1.0000000000000002
    - -0.12644457510911358
    - -0.1364657022256898
  - - 0.003987882352476587
    - -0.00403975282346258
    - 0.02857773512121273
    - -0.12644457510911283
    - 1.0000000000000002
    - -0.5733308582512341
  - - -0.0006631691730572798
    - 0.0009820021632014155
    - 0.035950329852161636
    - -0.13646570222569024
    - -0.5733308582512338
    - 0.9999999999999999
