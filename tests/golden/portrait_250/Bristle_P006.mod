MODULE Bristle_P006
  ! bristle painting program Bristle: module 7 of 8: part 6, strokes 518..627; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part006()
    ! stroke 518: source stroke 174, grey70
    IF nLastStroke < 518 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[81.353,189.523,15.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.0023,21.5789,37.7582,0.0000,30.6629,-1.2228],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_518;
      nLastStroke := 518;
    ENDIF
    ! stroke 519: source stroke 107, grey70
    IF nLastStroke < 519 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[2.4932,23.7711,34.5110,0.0000,31.7178,-52.7332],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_519;
      nLastStroke := 519;
    ENDIF
    ! stroke 520: source stroke 107, grey70
    IF nLastStroke < 520 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[136.510,180.267,15.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.0616,22.6121,36.2374,0.0000,31.1505,-53.1649],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_520;
      nLastStroke := 520;
    ENDIF
    ! stroke 521: source stroke 107, grey70
    IF nLastStroke < 521 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[138.905,187.492,15.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.5477,21.4639,37.9264,0.0000,30.6097,-52.6788],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_521;
      nLastStroke := 521;
    ENDIF
    ! stroke 522: source stroke 106, grey70
    IF nLastStroke < 522 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[197.918,121.785,15.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.9125,33.1301,19.8810,0.0000,36.9890,20.7529],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_522;
      nLastStroke := 522;
    ENDIF
    ! stroke 523: source stroke 106, grey70
    IF nLastStroke < 523 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[10.2699,33.2646,19.6627,0.0000,37.0726,20.1103],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_523;
      nLastStroke := 523;
    ENDIF
    ! stroke 524: source stroke 106, grey70
    IF nLastStroke < 524 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[189.631,121.539,15.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[9.6912,32.9269,20.2101,0.0000,36.8630,19.5315],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_524;
      nLastStroke := 524;
    ENDIF
    ! stroke 525: source stroke 117, grey70
    IF nLastStroke < 525 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[195.730,196.493,15.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.1183,21.2737,38.2042,0.0000,30.5222,106.5511],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_525;
      nLastStroke := 525;
    ENDIF
    ! stroke 526: source stroke 117, grey70
    IF nLastStroke < 526 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[197.780,192.598,15.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.3199,21.9614,37.1972,0.0000,30.8414,106.7528],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_526;
      nLastStroke := 526;
    ENDIF
    ! stroke 527: source stroke 117, grey70
    IF nLastStroke < 527 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[196.899,188.285,15.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.9885,22.6055,36.2471,0.0000,31.1474,106.4213],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_527;
      nLastStroke := 527;
    ENDIF
    ! stroke 528: source stroke 124, grey70
    IF nLastStroke < 528 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[3.1942,22.9988,35.6637,0.0000,31.3375,38.5939],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_528;
      nLastStroke := 528;
    ENDIF
    ! stroke 529: source stroke 124, grey70
    IF nLastStroke < 529 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[150.159,175.683,15.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[4.4359,23.4726,34.9577,0.0000,31.5697,39.8356],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_529;
      nLastStroke := 529;
    ENDIF
    ! stroke 530: source stroke 124, grey70
    IF nLastStroke < 530 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[157.297,178.327,15.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[5.7334,23.1510,35.4373,0.0000,31.4117,41.1331],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_530;
      nLastStroke := 530;
    ENDIF
    ! stroke 531: source stroke 97, grey70
    IF nLastStroke < 531 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[137.761,233.217,15.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.7385,13.9254,48.4355,0.0000,27.6392,-35.5973],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_531;
      nLastStroke := 531;
    ENDIF
    ! stroke 532: source stroke 97, grey70
    IF nLastStroke < 532 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[142.152,239.434,15.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.7661,12.9091,49.7678,0.0000,27.3231,-34.5697],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_532;
      nLastStroke := 532;
    ENDIF
    ! stroke 533: source stroke 97, grey70
    IF nLastStroke < 533 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[141.613,247.026,15.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.7572,11.5943,51.4592,0.0000,26.9465,-34.5786],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_533;
      nLastStroke := 533;
    ENDIF
    ! stroke 534: source stroke 173, grey70
    IF nLastStroke < 534 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-5.2047,12.9413,49.7259,0.0000,27.3328,-94.8717],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_534;
      nLastStroke := 534;
    ENDIF
    ! stroke 535: source stroke 173, grey70
    IF nLastStroke < 535 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[98.576,244.985,15.000],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-5.9157,12.0909,50.8247,0.0000,27.0844,-95.5827],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_535;
      nLastStroke := 535;
    ENDIF
    ! stroke 536: source stroke 206, grey30
    IF nLastStroke < 536 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-21.9393,14.3552,47.8655,0.0000,27.7792,-143.5276],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_536;
      nLastStroke := 536;
    ENDIF
    ! stroke 537: source stroke 206, grey30
    IF nLastStroke < 537 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[17.509,249.900,15.000],[0.00000000,0.26012268,-0.96557557,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-23.2576,14.7928,47.2815,0.0000,27.9257,-143.4123],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_537;
      nLastStroke := 537;
    ENDIF
    ! stroke 538: source stroke 195, grey30
    IF nLastStroke < 538 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[86.228,189.915,15.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.1271,21.4126,38.0013,0.0000,30.5860,-167.0836],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_538;
      nLastStroke := 538;
    ENDIF
    ! stroke 539: source stroke 195, grey30
    IF nLastStroke < 539 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[80.391,189.118,15.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.1657,21.6655,37.6314,0.0000,30.7031,-168.1222],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_539;
      nLastStroke := 539;
    ENDIF
    ! stroke 540: source stroke 192, grey30
    IF nLastStroke < 540 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[94.171,143.463,15.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.9420,28.7010,26.9468,0.0000,34.3522,-166.9568],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_540;
      nLastStroke := 540;
    ENDIF
    ! stroke 541: source stroke 192, grey30
    IF nLastStroke < 541 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[99.975,144.469,15.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.0263,28.4667,27.3139,0.0000,34.2194,-166.0411],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_541;
      nLastStroke := 541;
    ENDIF
    ! stroke 542: source stroke 131, grey30
    IF nLastStroke < 542 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[10.8071,28.4041,27.4118,0.0000,34.1840,-132.1136],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_542;
      nLastStroke := 542;
    ENDIF
    ! stroke 543: source stroke 131, grey30
    IF nLastStroke < 543 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[198.877,147.608,15.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.8403,29.0528,26.3944,0.0000,34.5528,-131.0803],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_543;
      nLastStroke := 543;
    ENDIF
    ! stroke 544: source stroke 131, grey30
    IF nLastStroke < 544 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[206.089,150.042,15.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.0459,28.9203,26.6027,0.0000,34.4771,-129.8748],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_544;
      nLastStroke := 544;
    ENDIF
    ! stroke 545: source stroke 177, grey30
    IF nLastStroke < 545 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[17.2212,16.3149,45.2202,0.0000,28.4649,-148.1352],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_545;
      nLastStroke := 545;
    ENDIF
    ! stroke 546: source stroke 177, grey30
    IF nLastStroke < 546 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[214.025,232.630,15.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.4159,16.3942,45.1116,0.0000,28.4942,-146.9404],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_546;
      nLastStroke := 546;
    ENDIF
    ! stroke 547: source stroke 130, grey30
    IF nLastStroke < 547 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[189.157,233.463,15.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.5340,15.1169,46.8464,0.0000,28.0367,-135.8392],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_547;
      nLastStroke := 547;
    ENDIF
    ! stroke 548: source stroke 130, grey30
    IF nLastStroke < 548 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[196.050,236.692,15.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.1008,14.8777,47.1678,0.0000,27.9545,-134.2724],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_548;
      nLastStroke := 548;
    ENDIF
    ! stroke 549: source stroke 130, grey30
    IF nLastStroke < 549 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[203.429,234.825,15.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.4762,15.5157,46.3083,0.0000,28.1761,-132.8969],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_549;
      nLastStroke := 549;
    ENDIF
    ! stroke 550: source stroke 121, grey30
    IF nLastStroke < 550 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[204.510,210.296,15.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.3470,19.4535,40.8306,0.0000,29.7159,-134.9628],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_550;
      nLastStroke := 550;
    ENDIF
    ! stroke 551: source stroke 121, grey30
    IF nLastStroke < 551 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[14.2678,19.1779,41.2233,0.0000,29.5988,-136.0420],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_551;
      nLastStroke := 551;
    ENDIF
    ! stroke 552: source stroke 196, grey30
    IF nLastStroke < 552 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[249.900,115.799,15.000],[0.00000000,0.20855117,0.97801146,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.0088,36.2431,14.7836,0.0000,38.9733,-47.9163],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_552;
      nLastStroke := 552;
    ENDIF
    ! stroke 553: source stroke 196, grey30
    IF nLastStroke < 553 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[249.900,121.700,15.000],[0.00000000,0.17256625,0.98499791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.2712,35.3079,16.3253,0.0000,38.3668,-51.8546],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_553;
      nLastStroke := 553;
    ENDIF
    ! stroke 554: source stroke 159, grey30
    IF nLastStroke < 554 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.229,0.100,15.000],[0.00000000,0.24036458,0.97068268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.8285,54.1930,-16.1531,0.0000,51.9600,-61.3554],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_554;
      nLastStroke := 554;
    ENDIF
    ! stroke 555: source stroke 159, grey30
    IF nLastStroke < 555 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[138.121,0.100,15.000],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.5035,54.2195,-16.2001,0.0000,51.9806,-149.3499],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_555;
      nLastStroke := 555;
    ENDIF
    ! stroke 556: source stroke 161, grey10
    IF nLastStroke < 556 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[1.6651,48.0504,-5.3230,0.0000,47.2727,-112.1217],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_556;
      nLastStroke := 556;
    ENDIF
    ! stroke 557: source stroke 161, grey10
    IF nLastStroke < 557 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[143.278,26.390,15.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.2101,48.7960,-6.6263,0.0000,47.8303,-111.5767],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_557;
      nLastStroke := 557;
    ENDIF
    ! stroke 558: source stroke 176, grey10
    IF nLastStroke < 558 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[171.075,57.882,15.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[5.9495,43.2596,2.9642,0.0000,43.7762,-171.7413],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_558;
      nLastStroke := 558;
    ENDIF
    ! stroke 559: source stroke 176, grey10
    IF nLastStroke < 559 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[176.391,60.419,15.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.6682,42.9109,3.5610,0.0000,43.5280,-171.0227],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_559;
      nLastStroke := 559;
    ENDIF
    ! stroke 560: source stroke 156, grey10
    IF nLastStroke < 560 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[183.599,6.855,15.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.7766,53.4637,-14.8567,0.0000,51.3930,-194.1267],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_560;
      nLastStroke := 560;
    ENDIF
    ! stroke 561: source stroke 156, grey10
    IF nLastStroke < 561 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[187.486,11.282,15.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[7.2861,52.6230,-13.3657,0.0000,50.7427,-193.6171],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_561;
      nLastStroke := 561;
    ENDIF
    ! stroke 562: source stroke 178, grey10
    IF nLastStroke < 562 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[3.7394,45.5450,-0.9698,0.0000,45.4248,-205.1770],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_562;
      nLastStroke := 562;
    ENDIF
    ! stroke 563: source stroke 178, grey10
    IF nLastStroke < 563 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[151.572,39.069,15.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.2994,46.4307,-2.5040,0.0000,46.0733,-205.6170],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_563;
      nLastStroke := 563;
    ENDIF
    ! stroke 564: source stroke 153, grey10
    IF nLastStroke < 564 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,16.210,15.000],[0.00000000,0.55229641,-0.83364781,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.4760,54.1270,-16.0356,0.0000,51.9086,-142.5734],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_564;
      nLastStroke := 564;
    ENDIF
    ! stroke 565: source stroke 153, grey10
    IF nLastStroke < 565 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[244.140,15.611,15.000],[0.00000000,0.55938229,-0.82890980,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.8181,53.9456,-15.7130,0.0000,51.7674,-144.2081],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_565;
      nLastStroke := 565;
    ENDIF
    ! stroke 566: source stroke 194, grey10
    IF nLastStroke < 566 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[245.500,57.706,15.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.2400,45.8134,-1.4341,0.0000,45.6207,-180.8440],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_566;
      nLastStroke := 566;
    ENDIF
    ! stroke 567: source stroke 194, grey10
    IF nLastStroke < 567 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[14.5979,46.3500,-2.3640,0.0000,46.0140,-181.4860],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_567;
      nLastStroke := 567;
    ENDIF
    ! stroke 568: source stroke 171, grey10
    IF nLastStroke < 568 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[193.944,89.566,15.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[9.5354,38.3011,11.3610,0.0000,40.3378,-195.1956],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_568;
      nLastStroke := 568;
    ENDIF
    ! stroke 569: source stroke 171, grey10
    IF nLastStroke < 569 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[197.526,94.243,15.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.1342,37.6224,12.4942,0.0000,39.8835,-194.5969],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_569;
      nLastStroke := 569;
    ENDIF
    ! stroke 570: source stroke 202, grey10
    IF nLastStroke < 570 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[236.672,114.797,15.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.1671,35.7537,15.5914,0.0000,38.6549,-233.3208],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_570;
      nLastStroke := 570;
    ENDIF
    ! stroke 571: source stroke 202, grey10
    IF nLastStroke < 571 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[235.923,120.640,15.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.2987,34.7871,17.1801,0.0000,38.0328,-233.1892],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_571;
      nLastStroke := 571;
    ENDIF
    ! stroke 572: source stroke 160, grey50
    IF nLastStroke < 572 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[10.6734,25.8397,31.3792,0.0000,32.7812,-204.4350],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_572;
      nLastStroke := 572;
    ENDIF
    ! stroke 573: source stroke 160, grey50
    IF nLastStroke < 573 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[190.661,171.083,15.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.2895,25.0959,32.5126,0.0000,32.3915,-203.8189],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_573;
      nLastStroke := 573;
    ENDIF
    ! stroke 574: source stroke 167, grey50
    IF nLastStroke < 574 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[225.905,163.548,15.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.6945,27.6385,28.6056,0.0000,33.7558,-220.4733],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_574;
      nLastStroke := 574;
    ENDIF
    ! stroke 575: source stroke 167, grey50
    IF nLastStroke < 575 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[225.390,157.680,15.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.3445,28.5191,27.2318,0.0000,34.2490,-220.8233],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_575;
      nLastStroke := 575;
    ENDIF
    ! stroke 576: source stroke 125, grey50
    IF nLastStroke < 576 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[157.737,189.883,15.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.0260,21.3061,38.1569,0.0000,30.5370,-189.6562],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_576;
      nLastStroke := 576;
    ENDIF
    ! stroke 577: source stroke 125, grey50
    IF nLastStroke < 577 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[6.8949,20.7322,38.9914,0.0000,30.2764,-188.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_577;
      nLastStroke := 577;
    ENDIF
    ! stroke 578: source stroke 139, grey50
    IF nLastStroke < 578 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[142.821,172.817,15.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.1177,23.8543,34.3863,0.0000,31.7594,-154.6092],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_578;
      nLastStroke := 578;
    ENDIF
    ! stroke 579: source stroke 139, grey50
    IF nLastStroke < 579 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[135.249,173.591,15.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.7985,23.6778,34.6508,0.0000,31.6714,-155.9284],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_579;
      nLastStroke := 579;
    ENDIF
    ! stroke 580: source stroke 139, grey50
    IF nLastStroke < 580 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[0.6756,24.3293,33.6723,0.0000,31.9985,-157.0512],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_580;
      nLastStroke := 580;
    ENDIF
    ! stroke 581: source stroke 116, grey50
    IF nLastStroke < 581 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[165.869,102.556,15.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[5.8711,35.5000,16.0094,0.0000,38.4906,-112.5612],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_581;
      nLastStroke := 581;
    ENDIF
    ! stroke 582: source stroke 116, grey50
    IF nLastStroke < 582 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[169.666,100.329,15.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.3768,35.9364,15.2901,0.0000,38.7735,-112.0555],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_582;
      nLastStroke := 582;
    ENDIF
    ! stroke 583: source stroke 116, grey50
    IF nLastStroke < 583 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[171.195,96.202,15.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.5263,36.6518,14.1070,0.0000,39.2412,-111.9060],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_583;
      nLastStroke := 583;
    ENDIF
    ! stroke 584: source stroke 166, grey50
    IF nLastStroke < 584 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[1.8335,41.6643,5.6873,0.0000,42.6483,-146.6983],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_584;
      nLastStroke := 584;
    ENDIF
    ! stroke 585: source stroke 166, grey50
    IF nLastStroke < 585 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[133.058,65.021,15.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.0613,41.5718,5.8446,0.0000,42.5835,-147.4706],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_585;
      nLastStroke := 585;
    ENDIF
    ! stroke 586: source stroke 163, grey50
    IF nLastStroke < 586 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[146.867,54.786,15.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.8118,43.4833,2.5808,0.0000,43.9359,-70.9355],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_586;
      nLastStroke := 586;
    ENDIF
    ! stroke 587: source stroke 163, grey50
    IF nLastStroke < 587 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[145.686,60.557,15.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.6951,42.4373,4.3704,0.0000,43.1924,-71.0523],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_587;
      nLastStroke := 587;
    ENDIF
    ! stroke 588: source stroke 150, grey50
    IF nLastStroke < 588 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[108.553,82.044,15.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.2535,38.6589,10.7620,0.0000,40.5790,-17.7600],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_588;
      nLastStroke := 588;
    ENDIF
    ! stroke 589: source stroke 150, grey50
    IF nLastStroke < 589 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[104.268,78.002,15.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.8126,39.3844,9.5440,0.0000,41.0715,-18.3192],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_589;
      nLastStroke := 589;
    ENDIF
    ! stroke 590: source stroke 144, grey50
    IF nLastStroke < 590 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-6.0733,36.2400,14.7886,0.0000,38.9713,-17.0752],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_590;
      nLastStroke := 590;
    ENDIF
    ! stroke 591: source stroke 144, grey50
    IF nLastStroke < 591 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[77.669,94.600,15.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.6592,36.9413,13.6269,0.0000,39.4318,-17.6611],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_591;
      nLastStroke := 591;
    ENDIF
    ! stroke 592: source stroke 193, grey50
    IF nLastStroke < 592 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[54.621,127.702,15.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.7048,32.1028,21.5403,0.0000,36.3569,2.5263],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_592;
      nLastStroke := 592;
    ENDIF
    ! stroke 593: source stroke 193, grey50
    IF nLastStroke < 593 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[60.322,129.185,15.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.8940,31.6993,22.1888,0.0000,36.1119,3.3371],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_593;
      nLastStroke := 593;
    ENDIF
    ! stroke 594: source stroke 179, grey50
    IF nLastStroke < 594 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[68.688,179.972,15.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.9796,23.4167,35.0411,0.0000,31.5421,18.7484],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_594;
      nLastStroke := 594;
    ENDIF
    ! stroke 595: source stroke 179, grey50
    IF nLastStroke < 595 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[62.798,180.066,15.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.0023,23.5742,34.8058,0.0000,31.6200,17.7257],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_595;
      nLastStroke := 595;
    ENDIF
    ! stroke 596: source stroke 199, grey50
    IF nLastStroke < 596 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-7.4984,26.3852,30.5428,0.0000,33.0720,-46.7911],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_596;
      nLastStroke := 596;
    ENDIF
    ! stroke 597: source stroke 199, grey50
    IF nLastStroke < 597 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[77.889,154.063,15.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.7550,27.2970,29.1357,0.0000,33.5674,-47.0477],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_597;
      nLastStroke := 597;
    ENDIF
    ! stroke 598: source stroke 223, grey50
    IF nLastStroke < 598 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[31.159,205.396,15.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.6683,20.8772,38.7810,0.0000,30.3417,-12.5173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_598;
      nLastStroke := 598;
    ENDIF
    ! stroke 599: source stroke 223, grey50
    IF nLastStroke < 599 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[36.595,207.666,15.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.8259,20.2648,39.6669,0.0000,30.0682,-11.6748],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_599;
      nLastStroke := 599;
    ENDIF
    ! stroke 600: source stroke 240, grey50
    IF nLastStroke < 600 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[24.551,244.424,15.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.4563,15.1937,46.7431,0.0000,28.0633,-15.7726],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_600;
      nLastStroke := 600;
    ENDIF
    ! stroke 601: source stroke 240, grey50
    IF nLastStroke < 601 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[19.095,242.205,15.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-22.3335,15.8783,45.8162,0.0000,28.3055,-16.6498],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_601;
      nLastStroke := 601;
    ENDIF
    ! stroke 602: source stroke 241, grey10
    IF nLastStroke < 602 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-20.5578,19.1338,41.2859,0.0000,29.5802,-31.5823],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_602;
      nLastStroke := 602;
    ENDIF
    ! stroke 603: source stroke 241, grey10
    IF nLastStroke < 603 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[24.785,224.245,15.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.9722,18.3073,42.4547,0.0000,29.2380,-30.9967],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_603;
      nLastStroke := 603;
    ENDIF
    ! stroke 604: source stroke 201, grey10
    IF nLastStroke < 604 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[17.249,200.545,15.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.7900,22.3402,36.6393,0.0000,31.0205,-19.3869],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_604;
      nLastStroke := 604;
    ENDIF
    ! stroke 605: source stroke 201, grey10
    IF nLastStroke < 605 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[12.019,197.833,15.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-20.5008,23.0397,35.6029,0.0000,31.3574,-20.0978],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_605;
      nLastStroke := 605;
    ENDIF
    ! stroke 606: source stroke 213, grey10
    IF nLastStroke < 606 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[87.182,183.930,15.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.8231,22.3520,36.6219,0.0000,31.0261,12.1041],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_606;
      nLastStroke := 606;
    ENDIF
    ! stroke 607: source stroke 213, grey10
    IF nLastStroke < 607 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[81.362,183.020,15.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.8385,22.6169,36.2303,0.0000,31.1528,11.0886],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_607;
      nLastStroke := 607;
    ENDIF
    ! stroke 608: source stroke 185, grey10
    IF nLastStroke < 608 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[144.667,66.522,15.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.5977,41.3726,6.1832,0.0000,42.4442,99.7810],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_608;
      nLastStroke := 608;
    ENDIF
    ! stroke 609: source stroke 185, grey10
    IF nLastStroke < 609 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[2.8355,42.3659,4.4922,0.0000,43.1419,100.0188],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_609;
      nLastStroke := 609;
    ENDIF
    ! stroke 610: source stroke 170, grey70
    IF nLastStroke < 610 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[11.8099,28.0434,27.9753,0.0000,33.9813,39.0304],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_610;
      nLastStroke := 610;
    ENDIF
    ! stroke 611: source stroke 170, grey70
    IF nLastStroke < 611 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[191.516,153.650,15.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.8711,27.8669,28.2503,0.0000,33.8828,38.0916],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_611;
      nLastStroke := 611;
    ENDIF
    ! stroke 612: source stroke 184, grey70
    IF nLastStroke < 612 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[199.903,190.753,15.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.6154,22.3302,36.6541,0.0000,31.0157,-49.3788],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_612;
      nLastStroke := 612;
    ENDIF
    ! stroke 613: source stroke 184, grey70
    IF nLastStroke < 613 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[199.986,184.863,15.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.3845,23.2547,35.2828,0.0000,31.4625,-49.6097],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_613;
      nLastStroke := 613;
    ENDIF
    ! stroke 614: source stroke 141, grey70
    IF nLastStroke < 614 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[135.103,233.598,15.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.1718,13.8415,48.5463,0.0000,27.6122,-40.8316],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_614;
      nLastStroke := 614;
    ENDIF
    ! stroke 615: source stroke 141, grey70
    IF nLastStroke < 615 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[137.038,239.161,15.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.6424,12.9067,49.7709,0.0000,27.3224,-40.3610],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_615;
      nLastStroke := 615;
    ENDIF
    ! stroke 616: source stroke 231, grey50
    IF nLastStroke < 616 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-3.1998,11.0655,52.1289,0.0000,26.8055,22.9682],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_616;
      nLastStroke := 616;
    ENDIF
    ! stroke 617: source stroke 231, grey50
    IF nLastStroke < 617 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[105.125,249.900,15.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.5435,11.1352,52.0410,0.0000,26.8238,21.6318],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_617;
      nLastStroke := 617;
    ENDIF
    ! stroke 618: source stroke 238, grey50
    IF nLastStroke < 618 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[115.793,242.670,15.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.0492,12.2836,50.5771,0.0000,27.1393,97.8557],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_618;
      nLastStroke := 618;
    ENDIF
    ! stroke 619: source stroke 238, grey50
    IF nLastStroke < 619 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[113.981,248.275,15.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.5065,11.3236,51.8029,0.0000,26.8736,97.3984],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_619;
      nLastStroke := 619;
    ENDIF
    ! stroke 620: source stroke 243, grey50
    IF nLastStroke < 620 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[79.568,234.692,15.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.7172,14.2781,47.9681,0.0000,27.7538,21.8138],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_620;
      nLastStroke := 620;
    ENDIF
    ! stroke 621: source stroke 243, grey50
    IF nLastStroke < 621 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[73.690,235.074,15.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.9612,14.3929,47.8154,0.0000,27.7917,20.5698],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_621;
      nLastStroke := 621;
    ENDIF
    ! stroke 622: source stroke 220, grey50
    IF nLastStroke < 622 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-15.5040,23.9434,34.2527,0.0000,31.8039,-5.7387],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_622;
      nLastStroke := 622;
    ENDIF
    ! stroke 623: source stroke 220, grey50
    IF nLastStroke < 623 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[31.663,181.895,15.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.3524,24.4718,33.4574,0.0000,32.0709,-6.5872],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_623;
      nLastStroke := 623;
    ENDIF
    ! stroke 624: source stroke 246, grey50
    IF nLastStroke < 624 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[45.263,138.213,15.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.4292,30.7348,23.7313,0.0000,35.5339,-0.9042],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_624;
      nLastStroke := 624;
    ENDIF
    ! stroke 625: source stroke 246, grey50
    IF nLastStroke < 625 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[50.917,139.866,15.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.6242,30.2827,24.4506,0.0000,35.2667,-0.0991],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_625;
      nLastStroke := 625;
    ENDIF
    ! stroke 626: source stroke 143, grey50
    IF nLastStroke < 626 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[130.250,176.307,15.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.9293,23.2225,35.3308,0.0000,31.4467,-7.6514],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_626;
      nLastStroke := 626;
    ENDIF
    ! stroke 627: source stroke 143, grey50
    IF nLastStroke < 627 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[0.1502,23.2217,35.3321,0.0000,31.4463,-8.4304],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_627;
      nLastStroke := 627;
    ENDIF
  ENDPROC
  PROC Stroke_518()
    MoveL [[81.353,189.523,6.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.353,189.523,5.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.353,189.523,0.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.402,186.795,-1.827],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.451,184.068,-3.653],[0.00000000,0.74422947,0.66792401,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.266,182.073,-5.000],[0.00000000,0.74167289,0.67076175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[84.556,181.362,-5.000],[0.00000000,0.74075964,0.67177017,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[85.187,179.819,-5.000],[0.00000000,0.74075964,0.67177017,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[85.715,178.528,-5.000],[0.00000000,0.73483767,0.67824302,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[86.287,177.255,-5.000],[0.00000000,0.72885915,0.68466367,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[86.314,177.196,-5.000],[0.00000000,0.72885915,0.68466367,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[86.860,175.983,-5.000],[0.00000000,0.72429142,0.68949397,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[87.438,174.785,-5.000],[0.00000000,0.71969169,0.69429380,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[87.466,174.728,-5.000],[0.00000000,0.71969169,0.69429380,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[88.016,173.587,-5.000],[0.00000000,0.71453362,0.69960110,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[88.600,172.464,-5.000],[0.00000000,0.70933642,0.70487009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[88.628,172.409,-5.000],[0.00000000,0.70933642,0.70487009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[89.183,171.340,-5.000],[0.00000000,0.70348015,0.71071491,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[89.774,170.290,-5.000],[0.00000000,0.69757572,0.71651107,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[89.803,170.239,-5.000],[0.00000000,0.69757572,0.71651107,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[90.364,169.241,-5.000],[0.00000000,0.69088974,0.72296014,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[90.962,168.264,-5.000],[0.00000000,0.68414414,0.72934683,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[90.992,168.216,-5.000],[0.00000000,0.68414414,0.72934683,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[91.560,167.288,-5.000],[0.00000000,0.67646822,0.73647182,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[92.166,166.384,-5.000],[0.00000000,0.66871811,0.74351603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[92.196,166.340,-5.000],[0.00000000,0.66871811,0.74351603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[92.773,165.481,-5.000],[0.00000000,0.65985789,0.75139042,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[93.390,164.650,-5.000],[0.00000000,0.65090496,0.75915923,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[93.709,164.220,-5.000],[0.00000000,0.65090496,0.75915923,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[93.897,163.968,-5.000],[0.00000000,0.64614807,0.76321208,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[94.007,163.820,-4.885],[0.00000000,0.64334375,0.76557744,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[94.320,163.431,-4.573],[0.00000000,0.63571925,0.77192035,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[94.327,163.422,-4.566],[0.00000000,0.63571925,0.77192035,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[94.632,163.043,-4.262],[0.00000000,0.63016597,0.77646047,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[94.949,162.673,-3.957],[0.00000000,0.62458026,0.78096063,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[95.265,162.303,-3.653],[0.00000000,0.62164008,0.78330301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[95.587,161.938,-3.349],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,0.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,5.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,6.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,15.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_519()
    MoveL [[139.232,173.159,6.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.232,173.159,5.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.232,173.159,0.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.610,173.259,-2.737],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.230,173.341,-5.000],[0.00000000,0.29056617,0.95685490,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.988,173.359,-5.000],[0.00000000,0.28883306,0.95737948,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.359,173.641,-5.000],[0.00000000,0.26507234,0.96422853,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[152.849,173.673,-5.000],[0.00000000,0.26354415,0.96464733,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[157.099,173.948,-5.000],[0.00000000,0.24947378,0.96838155,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.348,174.239,-5.000],[0.00000000,0.23465268,0.97207928,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[161.653,174.260,-5.000],[0.00000000,0.23366280,0.97231769,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[165.597,174.530,-5.000],[0.00000000,0.21986842,0.97552954,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.540,174.818,-5.000],[0.00000000,0.20524898,0.97870979,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[169.845,174.840,-5.000],[0.00000000,0.20420897,0.97892732,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[173.483,175.106,-5.000],[0.00000000,0.19059711,0.98166835,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.119,175.390,-5.000],[0.00000000,0.17608163,0.98437557,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[177.424,175.414,-5.000],[0.00000000,0.17497845,0.98457226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[180.755,175.675,-5.000],[0.00000000,0.16145680,0.98687978,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.085,175.956,-5.000],[0.00000000,0.14694507,0.98914465,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[184.390,175.981,-5.000],[0.00000000,0.14576314,0.98931952,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[187.416,176.237,-5.000],[0.00000000,0.13223103,0.99121892,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.439,176.514,-5.000],[0.00000000,0.11761069,0.99305978,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[190.743,176.542,-5.000],[0.00000000,0.11633063,0.99321054,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[193.463,176.792,-5.000],[0.00000000,0.10266664,0.99471582,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.181,177.066,-5.000],[0.00000000,0.08779992,0.99613813,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.484,177.097,-5.000],[0.00000000,0.08639676,0.99626081,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[198.899,177.340,-5.000],[0.00000000,0.07243930,0.99737282,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[200.806,177.555,-5.000],[0.00000000,0.06033900,0.99817794,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[201.310,177.611,-4.683],[0.00000000,0.05714220,0.99836605,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[203.722,177.882,-3.166],[0.00000000,0.06378815,0.99796346,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.147,177.968,-1.649],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,0.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,5.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,6.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,15.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_520()
    MoveL [[136.510,180.267,6.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.510,180.267,5.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.510,180.267,0.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.268,180.421,-4.225],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[144.508,180.449,-5.000],[0.00000000,0.29879469,0.95431742,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[147.825,180.525,-5.000],[0.00000000,0.29872633,0.95433882,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.382,180.631,-5.000],[0.00000000,0.28440009,0.95870568,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[152.688,180.638,-5.000],[0.00000000,0.28345151,0.95898657,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[156.939,180.736,-5.000],[0.00000000,0.27018079,0.96280961,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.189,180.838,-5.000],[0.00000000,0.25616153,0.96663399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[161.496,180.846,-5.000],[0.00000000,0.25517351,0.96689528,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[165.440,180.941,-5.000],[0.00000000,0.24229082,0.97020367,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.384,181.040,-5.000],[0.00000000,0.22858478,0.97352401,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[169.690,181.047,-5.000],[0.00000000,0.22754571,0.97376740,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[173.328,181.138,-5.000],[0.00000000,0.21498714,0.97661688,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.966,181.234,-5.000],[0.00000000,0.20152577,0.97948321,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[177.272,181.242,-5.000],[0.00000000,0.20042229,0.97970960,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[180.603,181.329,-5.000],[0.00000000,0.18813542,0.98214310,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.934,181.421,-5.000],[0.00000000,0.17485796,0.98459367,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[184.241,181.430,-5.000],[0.00000000,0.17367394,0.98480321,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[187.266,181.513,-5.000],[0.00000000,0.16161366,0.98685410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.290,181.602,-5.000],[0.00000000,0.14846257,0.98891803,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[190.596,181.611,-5.000],[0.00000000,0.14717772,0.98911006,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[193.315,181.691,-5.000],[0.00000000,0.13530250,0.99080434,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.033,181.776,-5.000],[0.00000000,0.12221869,0.99250320,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.339,181.786,-5.000],[0.00000000,0.12080649,0.99267608,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[198.751,181.861,-5.000],[0.00000000,0.10907402,0.99403363,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.163,181.943,-5.000],[0.00000000,0.09599074,0.99538223,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[202.121,181.976,-5.000],[0.00000000,0.09091178,0.99585895,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[203.575,182.025,-4.091],[0.00000000,0.08321785,0.99653138,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[205.987,182.111,-2.583],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,0.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,5.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,6.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,15.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_521()
    MoveL [[138.905,187.492,6.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.905,187.492,5.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.905,187.492,0.000],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.283,187.592,-2.737],[0.00000000,0.29882023,0.95430942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.903,187.674,-5.000],[0.00000000,0.30690731,0.95173941,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.662,187.691,-5.000],[0.00000000,0.30859986,0.95119195,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.040,187.611,-5.000],[0.00000000,0.30476082,0.95242892,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[152.527,187.602,-5.000],[0.00000000,0.30326536,0.95290614,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[156.779,187.525,-5.000],[0.00000000,0.29079130,0.95678651,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.031,187.438,-5.000],[0.00000000,0.27757521,0.96070391,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[161.337,187.432,-5.000],[0.00000000,0.27659360,0.96098698,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[165.283,187.351,-5.000],[0.00000000,0.26461981,0.96435282,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.228,187.261,-5.000],[0.00000000,0.25182957,0.96777160,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[169.534,187.254,-5.000],[0.00000000,0.25079703,0.96803970,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[173.173,187.171,-5.000],[0.00000000,0.23928945,0.97094828,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.812,187.078,-5.000],[0.00000000,0.22688636,0.97392124,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[177.119,187.070,-5.000],[0.00000000,0.22578956,0.97417610,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[180.451,186.984,-5.000],[0.00000000,0.21473634,0.97667206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.783,186.887,-5.000],[0.00000000,0.20270015,0.97924085,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[184.090,186.878,-5.000],[0.00000000,0.20152299,0.97948378,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[187.115,186.790,-5.000],[0.00000000,0.19093578,0.98160253,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.141,186.690,-5.000],[0.00000000,0.17926565,0.98380070,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[190.447,186.680,-5.000],[0.00000000,0.17798784,0.98403269,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[193.167,186.590,-5.000],[0.00000000,0.16790735,0.98580278,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.885,186.486,-5.000],[0.00000000,0.15662638,0.98765792,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.192,186.474,-5.000],[0.00000000,0.15522133,0.98787972,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[198.604,186.382,-5.000],[0.00000000,0.14572939,0.98932449,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[200.496,186.298,-5.000],[0.00000000,0.13722582,0.99053979,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[201.016,186.275,-4.675],[0.00000000,0.13489481,0.99085992,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[202.222,186.221,-3.920],[0.00000000,0.11881316,0.99291663,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[203.428,186.168,-3.166],[0.00000000,0.10271698,0.99471062,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[205.841,186.253,-1.657],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,0.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,5.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,6.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,15.000],[0.00000000,0.08283173,0.99656355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_522()
    MoveL [[197.918,121.785,6.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.918,121.785,5.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.918,121.785,0.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.843,124.316,-1.583],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.768,126.848,-3.166],[0.00000000,0.77456587,0.63249325,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.843,129.379,-4.749],[0.00000000,0.78959744,0.61362520,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.855,129.781,-5.000],[0.00000000,0.79051160,0.61244706,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.987,134.273,-5.000],[0.00000000,0.80064747,0.59913574,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.119,138.764,-5.000],[0.00000000,0.81064601,0.58553655,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.296,144.761,-5.000],[0.00000000,0.82426453,0.56620489,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.493,150.758,-5.000],[0.00000000,0.83718904,0.54691362,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.707,157.308,-5.000],[0.00000000,0.85055607,0.52588437,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.904,163.304,-5.000],[0.00000000,0.86298402,0.50523121,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.119,169.300,-5.000],[0.00000000,0.87480342,0.48447805,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.277,173.701,-5.000],[0.00000000,0.88307811,0.46922602,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.435,178.101,-5.000],[0.00000000,0.89126137,0.45349000,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.593,182.478,-5.000],[0.00000000,0.89375145,0.44856254,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[199.582,183.237,-5.000],[0.00000000,0.89277351,0.45050578,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[199.530,186.857,-2.737],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,0.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,5.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,6.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,15.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_523()
    MoveL [[193.819,120.183,6.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.819,120.183,5.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.819,120.183,0.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.722,123.454,-2.045],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.625,126.725,-4.091],[0.00000000,0.76559423,0.64332378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.586,128.179,-5.000],[0.00000000,0.76923931,0.63896079,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.537,129.996,-5.000],[0.00000000,0.77377011,0.63346650,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[193.421,134.318,-5.000],[0.00000000,0.78387239,0.62092196,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.305,138.639,-5.000],[0.00000000,0.79385526,0.60810676,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.145,144.637,-5.000],[0.00000000,0.80829672,0.58877535,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.015,150.635,-5.000],[0.00000000,0.82202170,0.56945616,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.874,157.188,-5.000],[0.00000000,0.83595688,0.54879514,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.745,163.187,-5.000],[0.00000000,0.84917729,0.52810788,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.645,169.186,-5.000],[0.00000000,0.86177131,0.50729696,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.582,172.951,-5.000],[0.00000000,0.86919162,0.49447541,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.519,176.717,-5.000],[0.00000000,0.87655410,0.48130335,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.425,182.375,-5.000],[0.00000000,0.88778205,0.46026409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.377,185.693,-5.000],[0.00000000,0.88793951,0.45996024,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.344,188.034,-3.537],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,0.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,5.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,6.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,15.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_524()
    MoveL [[189.631,121.539,6.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.631,121.539,5.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.631,121.539,0.000],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.556,124.071,-1.583],[0.00000000,0.76514829,0.64385410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.482,126.602,-3.166],[0.00000000,0.75649700,0.65399716,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.272,129.126,-4.749],[0.00000000,0.75388126,0.65701069,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[189.238,129.527,-5.000],[0.00000000,0.75485740,0.65588895,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.864,134.030,-5.000],[0.00000000,0.76575506,0.64313233,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.490,138.533,-5.000],[0.00000000,0.77653111,0.63007892,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.993,144.512,-5.000],[0.00000000,0.79176077,0.61083130,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.539,150.495,-5.000],[0.00000000,0.80625782,0.59156430,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.039,157.087,-5.000],[0.00000000,0.82082725,0.57117653,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.585,163.069,-5.000],[0.00000000,0.83481105,0.55053657,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.171,169.055,-5.000],[0.00000000,0.84815577,0.52974691,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.865,173.479,-5.000],[0.00000000,0.85725402,0.51489373,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.560,177.903,-5.000],[0.00000000,0.86628582,0.49954867,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.409,180.088,-5.000],[0.00000000,0.87406490,0.48580916,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.257,182.272,-5.000],[0.00000000,0.88167980,0.47184821,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[185.247,183.031,-5.000],[0.00000000,0.88279573,0.46975707,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[185.195,186.651,-2.737],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,0.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,5.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,6.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,15.000],[0.00000000,0.88805053,0.45974585,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_525()
    MoveL [[195.730,196.493,6.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.730,196.493,5.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.730,196.493,0.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.223,196.136,-1.583],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.716,195.779,-3.166],[0.00000000,0.99870348,-0.05090540,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[189.452,195.706,-3.957],[0.00000000,0.99757608,-0.06958426,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[188.187,195.633,-4.749],[0.00000000,0.99609670,-0.08826871,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[187.786,195.610,-5.000],[0.00000000,0.99586113,-0.09088785,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[186.897,195.559,-5.000],[0.00000000,0.99531434,-0.09669211,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[183.079,195.339,-5.000],[0.00000000,0.99355174,-0.11337961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.270,194.990,-5.000],[0.00000000,0.99169687,-0.12859754,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[178.977,194.963,-5.000],[0.00000000,0.99145671,-0.13043613,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[174.874,194.586,-5.000],[0.00000000,0.98882482,-0.14908211,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.785,194.089,-5.000],[0.00000000,0.98604602,-0.16647297,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[170.490,194.054,-5.000],[0.00000000,0.98574111,-0.16826901,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[166.105,193.521,-5.000],[0.00000000,0.98197153,-0.18902889,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.736,192.877,-5.000],[0.00000000,0.97796246,-0.20878080,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[161.108,192.784,-5.000],[0.00000000,0.97714321,-0.21258209,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[156.775,192.145,-5.000],[0.00000000,0.97605470,-0.21752521,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[156.037,191.968,-5.000],[0.00000000,0.97688950,-0.21374497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.517,191.122,-2.737],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.259,190.098,0.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.259,190.098,5.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.259,190.098,6.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.259,190.098,15.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_526()
    MoveL [[197.780,192.598,6.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.780,192.598,5.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.780,192.598,0.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.540,192.136,-2.045],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.300,191.675,-4.091],[0.00000000,0.99965713,-0.02618448,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[189.863,191.448,-5.000],[0.00000000,0.99941592,-0.03417346,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[188.067,191.165,-5.000],[0.00000000,0.99902216,-0.04421235,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[187.605,191.092,-5.000],[0.00000000,0.99887856,-0.04734583,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[183.910,190.509,-5.000],[0.00000000,0.99782800,-0.06587329,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.233,189.827,-5.000],[0.00000000,0.99655888,-0.08288787,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[179.941,189.773,-5.000],[0.00000000,0.99639961,-0.08478101,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[175.972,189.037,-5.000],[0.00000000,0.99446506,-0.10506779,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.021,188.209,-5.000],[0.00000000,0.99227516,-0.12405648,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[171.729,188.148,-5.000],[0.00000000,0.99204186,-0.12590851,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[167.485,187.259,-5.000],[0.00000000,0.98896407,-0.14815553,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.261,186.285,-5.000],[0.00000000,0.98555537,-0.16935350,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[162.968,186.217,-5.000],[0.00000000,0.98523665,-0.17119794,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[160.709,185.696,-5.000],[0.00000000,0.98284679,-0.18442394,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.450,185.175,-5.000],[0.00000000,0.98022065,-0.19790775,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.224,184.400,-5.000],[0.00000000,0.98054271,-0.19630586,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[153.942,184.092,-4.176],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[147.445,182.531,0.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[147.445,182.531,5.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.445,182.531,6.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.445,182.531,15.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_527()
    MoveL [[196.899,188.285,6.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.899,188.285,5.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.899,188.285,0.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.392,187.928,-1.583],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[193.138,187.750,-2.374],[0.00000000,0.99988349,-0.01526456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[191.884,187.571,-3.166],[0.00000000,0.99999984,-0.00057304,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[189.436,186.923,-4.749],[0.00000000,0.99993106,0.01174175,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[189.047,186.820,-5.000],[0.00000000,0.99995933,0.00901872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.313,186.625,-5.000],[0.00000000,0.99999253,0.00386533,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.742,185.679,-5.000],[0.00000000,0.99986239,-0.01658903,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.189,184.664,-5.000],[0.00000000,0.99936862,-0.03552974,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[180.906,184.583,-5.000],[0.00000000,0.99929886,-0.03744055,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[177.070,183.488,-5.000],[0.00000000,0.99823148,-0.05944670,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.253,182.329,-5.000],[0.00000000,0.99678304,-0.08014717,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[172.968,182.242,-5.000],[0.00000000,0.99663033,-0.08202433,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[168.866,180.997,-5.000],[0.00000000,0.99438456,-0.10582694,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.782,179.692,-5.000],[0.00000000,0.99170050,-0.12856954,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[164.297,179.538,-5.000],[0.00000000,0.99128341,-0.13174671,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[162.211,178.871,-5.000],[0.00000000,0.98797538,-0.15461128,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.125,178.205,-5.000],[0.00000000,0.98409177,-0.17766088,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[159.387,178.028,-5.000],[0.00000000,0.98352240,-0.18078630,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[155.866,177.182,-2.737],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.608,176.159,0.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[151.608,176.159,5.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.608,176.159,6.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.608,176.159,15.000],[0.00000000,0.98066991,-0.19566945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_528()
    MoveL [[142.961,178.157,6.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.961,178.157,5.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.961,178.157,0.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.909,182.536,-2.737],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.866,186.156,-5.000],[0.00000000,0.89470825,0.44665104,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[142.857,186.915,-5.000],[0.00000000,0.89596484,0.44412499,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[143.090,191.288,-5.000],[0.00000000,0.89316417,0.44973076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[143.123,191.903,-5.000],[0.00000000,0.89175968,0.45250931,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[143.347,196.101,-5.000],[0.00000000,0.88263973,0.47005012,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.591,200.299,-5.000],[0.00000000,0.87249758,0.48861843,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[143.614,200.693,-5.000],[0.00000000,0.87148394,0.49042405,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[143.834,204.496,-5.000],[0.00000000,0.86235341,0.50630683,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.077,208.298,-5.000],[0.00000000,0.85208555,0.52340254,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[144.102,208.692,-5.000],[0.00000000,0.85093631,0.52526887,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[144.319,212.100,-5.000],[0.00000000,0.84186448,0.53968898,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.560,215.505,-5.000],[0.00000000,0.83151544,0.55550164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[144.588,215.899,-5.000],[0.00000000,0.83019773,0.55746904,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[144.801,218.911,-5.000],[0.00000000,0.82129133,0.57050903,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.041,221.922,-5.000],[0.00000000,0.81093526,0.58513589,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[145.048,222.006,-5.000],[0.00000000,0.81060547,0.58559266,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[145.080,222.407,-4.749],[0.00000000,0.80904211,0.58775068,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[145.180,223.670,-3.957],[0.00000000,0.79645341,0.60469990,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[145.281,224.932,-3.166],[0.00000000,0.78352889,0.62135535,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[145.224,227.464,-1.583],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.167,229.996,0.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[145.167,229.996,5.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.167,229.996,6.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.167,229.996,15.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_529()
    MoveL [[150.159,175.683,6.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.159,175.683,5.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.159,175.683,0.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.079,182.406,-4.202],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[150.064,183.682,-5.000],[0.00000000,0.88859554,0.45869158,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[150.025,187.000,-5.000],[0.00000000,0.88854171,0.45879586,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.968,191.594,-5.000],[0.00000000,0.87736024,0.47983227,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.963,191.990,-5.000],[0.00000000,0.87639747,0.48158849,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.910,196.188,-5.000],[0.00000000,0.86593485,0.50015680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.851,200.386,-5.000],[0.00000000,0.85435602,0.51968817,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.846,200.782,-5.000],[0.00000000,0.85327490,0.52146135,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.793,204.585,-5.000],[0.00000000,0.84257668,0.53857640,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.733,208.387,-5.000],[0.00000000,0.83062968,0.55682522,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.726,208.783,-5.000],[0.00000000,0.82940281,0.55865103,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.673,212.190,-5.000],[0.00000000,0.81844903,0.57457913,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.611,215.596,-5.000],[0.00000000,0.80608423,0.59180083,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.604,215.992,-5.000],[0.00000000,0.80467420,0.59371662,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[149.550,219.003,-5.000],[0.00000000,0.79343985,0.60864867,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.488,222.014,-5.000],[0.00000000,0.78059174,0.62504122,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[149.455,223.571,-5.000],[0.00000000,0.77395757,0.63323746,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[149.425,225.025,-4.091],[0.00000000,0.76770798,0.64079985,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[149.357,228.036,-2.208],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.278,231.569,0.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[149.278,231.569,5.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.278,231.569,6.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.278,231.569,15.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_530()
    MoveL [[157.297,178.327,6.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.297,178.327,5.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.297,178.327,0.000],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[157.245,182.706,-2.737],[0.00000000,0.88861624,0.45865148,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.202,186.326,-5.000],[0.00000000,0.88224975,0.47078167,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[157.193,187.085,-5.000],[0.00000000,0.88089407,0.47331346,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[157.022,189.268,-5.000],[0.00000000,0.87143660,0.49050815,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.851,191.451,-5.000],[0.00000000,0.86173278,0.50736242,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[156.802,192.073,-5.000],[0.00000000,0.86013042,0.51007418,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[156.473,196.275,-5.000],[0.00000000,0.84824398,0.52960566,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.112,200.474,-5.000],[0.00000000,0.83515623,0.55001280,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[156.078,200.866,-5.000],[0.00000000,0.83402122,0.55173237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[155.751,204.673,-5.000],[0.00000000,0.82165085,0.56999113,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.389,208.476,-5.000],[0.00000000,0.80793207,0.58927564,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[155.351,208.868,-5.000],[0.00000000,0.80664641,0.59103432,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[155.026,212.280,-5.000],[0.00000000,0.79367282,0.60834485,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.663,215.687,-5.000],[0.00000000,0.77917040,0.62681217,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[154.621,216.078,-5.000],[0.00000000,0.77769520,0.62864153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[154.299,219.095,-5.000],[0.00000000,0.76394535,0.64528095,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.934,222.106,-5.000],[0.00000000,0.74844003,0.66320247,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[153.922,222.205,-5.000],[0.00000000,0.74800685,0.66369101,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[153.874,222.604,-4.749],[0.00000000,0.74624383,0.66567270,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[153.569,225.118,-3.166],[0.00000000,0.75148103,0.65975470,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.512,227.650,-1.583],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,0.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,5.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,6.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,15.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_531()
    MoveL [[137.761,233.217,6.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.761,233.217,5.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.761,233.217,0.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.301,235.019,-4.191],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[130.055,235.366,-5.000],[0.00000000,0.44732249,0.89437273,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.324,235.570,-5.000],[0.00000000,0.45408514,0.89095830,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[127.399,236.282,-5.000],[0.00000000,0.45721049,0.88935851,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[126.436,236.638,-5.000],[0.00000000,0.44378645,0.89613257,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[125.473,236.993,-5.000],[0.00000000,0.43034337,0.90266527,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[124.492,237.297,-5.000],[0.00000000,0.41800859,0.90844307,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[123.512,237.601,-5.000],[0.00000000,0.40564946,0.91402873,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[123.159,237.710,-5.000],[0.00000000,0.40340095,0.91502332,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[120.845,238.427,-5.000],[0.00000000,0.37944311,0.92521507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.505,239.050,-5.000],[0.00000000,0.35735427,0.93396891,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[118.159,239.142,-5.000],[0.00000000,0.35548255,0.93468292,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[115.473,239.857,-5.000],[0.00000000,0.33358362,0.94272051,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.765,240.487,-5.000],[0.00000000,0.31332128,0.94964718,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[112.423,240.566,-5.000],[0.00000000,0.31171119,0.95017690,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[109.374,241.276,-5.000],[0.00000000,0.29133261,0.95662182,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.307,241.907,-5.000],[0.00000000,0.27240713,0.96218208,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[105.968,241.977,-5.000],[0.00000000,0.27099020,0.96258211,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[102.562,242.678,-5.000],[0.00000000,0.25176720,0.96778783,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.142,243.309,-5.000],[0.00000000,0.23384855,0.97227303,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[98.804,243.371,-5.000],[0.00000000,0.23258046,0.97257716,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[95.046,244.063,-5.000],[0.00000000,0.21425327,0.97677814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.276,244.690,-5.000],[0.00000000,0.19710723,0.98038194,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[89.727,244.947,-5.000],[0.00000000,0.19183171,0.98142784,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[89.330,245.013,-4.749],[0.00000000,0.19048209,0.98169067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[86.832,245.428,-3.166],[0.00000000,0.16782306,0.98581713,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.314,245.699,-1.583],[0.00000000,0.15361709,0.98813045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,0.000],[0.00000000,0.15361709,0.98813045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,5.000],[0.00000000,0.15361709,0.98813045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,6.000],[0.00000000,0.15361709,0.98813045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,15.000],[0.00000000,0.15361709,0.98813045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_532()
    MoveL [[142.152,239.434,6.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.152,239.434,5.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.152,239.434,0.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.446,241.583,-5.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[133.362,241.886,-5.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[131.250,242.475,-5.000],[0.00000000,0.43049081,0.90259496,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.125,243.015,-5.000],[0.00000000,0.40980371,0.91217373,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.000,243.555,-5.000],[0.00000000,0.38597466,0.92250938,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.856,244.014,-5.000],[0.00000000,0.36415291,0.93133917,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[124.536,244.083,-5.000],[0.00000000,0.36220257,0.93209941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[122.073,244.611,-5.000],[0.00000000,0.34051352,0.94023962,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.595,245.068,-5.000],[0.00000000,0.32060770,0.94721207,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[119.270,245.128,-5.000],[0.00000000,0.31889977,0.94778845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[116.468,245.645,-5.000],[0.00000000,0.29878464,0.95432056,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.654,246.097,-5.000],[0.00000000,0.28026089,0.95992387,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[113.327,246.150,-5.000],[0.00000000,0.27874613,0.96036482,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[110.186,246.655,-5.000],[0.00000000,0.25981935,0.96565724,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.036,247.103,-5.000],[0.00000000,0.24232163,0.97019598,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[106.706,247.149,-5.000],[0.00000000,0.24096287,0.97053433,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[103.226,247.643,-5.000],[0.00000000,0.22295132,0.97482958,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.739,248.084,-5.000],[0.00000000,0.20623142,0.97850324,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[99.408,248.126,-5.000],[0.00000000,0.20500030,0.97876191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[95.589,248.608,-5.000],[0.00000000,0.18770346,0.98222574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.765,249.041,-5.000],[0.00000000,0.17158126,0.98516997,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[91.051,249.122,-5.000],[0.00000000,0.16916852,0.98558714,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[89.361,249.314,-3.937],[0.00000000,0.16346128,0.98654975,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.275,249.550,-2.625],[0.00000000,0.14917184,0.98881129,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.183,249.725,-1.312],[0.00000000,0.14190800,0.98987985,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,0.000],[0.00000000,0.14190800,0.98987985,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,5.000],[0.00000000,0.14190800,0.98987985,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,6.000],[0.00000000,0.14190800,0.98987985,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,15.000],[0.00000000,0.14190800,0.98987985,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_533()
    MoveL [[141.613,247.026,6.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.613,247.026,5.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.613,247.026,0.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.490,248.734,-5.000],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[135.080,248.849,-4.665],[0.00000000,0.43573506,0.90007497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[134.128,249.114,-3.887],[0.00000000,0.41991583,0.90756305,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[133.176,249.380,-3.110],[0.00000000,0.40396798,0.91477313,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[132.196,249.510,-2.332],[0.00000000,0.38124419,0.92447438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[131.216,249.640,-1.555],[0.00000000,0.35835550,0.93358520,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,0.000],[0.00000000,0.34519105,0.93853244,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,5.000],[0.00000000,0.34519105,0.93853244,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,6.000],[0.00000000,0.34519105,0.93853244,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,15.000],[0.00000000,0.34519105,0.93853244,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_534()
    MoveL [[101.295,239.759,6.000],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.295,239.759,5.000],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.295,239.759,0.000],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.137,237.597,-2.929],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[96.109,237.062,-3.653],[0.00000000,0.00278474,-0.99999612,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[95.094,236.504,-4.377],[0.00000000,0.00847516,-0.99996409,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[94.221,236.024,-5.000],[0.00000000,0.01743226,-0.99984805,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[94.078,235.946,-5.000],[0.00000000,0.01889289,-0.99982151,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[93.087,235.346,-5.000],[0.00000000,0.02930856,-0.99957041,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[93.019,235.305,-5.000],[0.00000000,0.02930856,-0.99957041,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[91.960,234.664,-5.000],[0.00000000,0.03860636,-0.99925450,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[90.925,233.984,-5.000],[0.00000000,0.04790082,-0.99885210,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[90.858,233.940,-5.000],[0.00000000,0.04790082,-0.99885210,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[89.756,233.216,-5.000],[0.00000000,0.05622512,-0.99841812,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[88.678,232.456,-5.000],[0.00000000,0.06454550,-0.99791476,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[88.612,232.409,-5.000],[0.00000000,0.06454550,-0.99791476,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[87.468,231.601,-5.000],[0.00000000,0.07202355,-0.99740293,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[86.349,230.760,-5.000],[0.00000000,0.07949756,-0.99683506,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[86.283,230.711,-5.000],[0.00000000,0.07949756,-0.99683506,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[85.099,229.820,-5.000],[0.00000000,0.08623901,-0.99627448,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[83.939,228.898,-5.000],[0.00000000,0.09297651,-0.99566830,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[83.874,228.846,-5.000],[0.00000000,0.09297651,-0.99566830,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[82.649,227.872,-5.000],[0.00000000,0.10191464,-0.99479315,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[81.460,226.855,-5.000],[0.00000000,0.11084456,-0.99383776,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[79.733,225.378,-5.000],[0.00000000,0.11084456,-0.99383776,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[79.149,224.879,-5.000],[0.00000000,0.11223093,-0.99368215,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[77.512,223.478,-3.653],[0.00000000,0.11612197,-0.99323496,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.332,221.532,-1.827],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,0.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,5.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,6.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,15.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_535()
    MoveL [[98.576,244.985,6.000],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.576,244.985,5.000],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.576,244.985,0.000],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.534,242.883,-2.848],[0.00000000,0.00290578,0.99999578,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[93.391,242.288,-3.653],[0.00000000,0.00276762,-0.99999617,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[92.261,241.667,-4.459],[0.00000000,0.00844092,-0.99996437,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[91.502,241.250,-5.000],[0.00000000,0.01544573,-0.99988071,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[91.132,241.047,-5.000],[0.00000000,0.01886328,-0.99982207,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[90.029,240.380,-5.000],[0.00000000,0.02928358,-0.99957114,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[89.973,240.346,-5.000],[0.00000000,0.02928358,-0.99957114,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[88.815,239.645,-5.000],[0.00000000,0.03858472,-0.99925533,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[87.683,238.902,-5.000],[0.00000000,0.04788252,-0.99885297,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[87.626,238.864,-5.000],[0.00000000,0.04788252,-0.99885297,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[86.437,238.083,-5.000],[0.00000000,0.05620922,-0.99841901,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[85.275,237.263,-5.000],[0.00000000,0.06453201,-0.99791564,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[85.217,237.222,-5.000],[0.00000000,0.06453201,-0.99791564,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[83.997,236.361,-5.000],[0.00000000,0.07201180,-0.99740378,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[82.804,235.464,-5.000],[0.00000000,0.07948754,-0.99683586,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[82.746,235.420,-5.000],[0.00000000,0.07948754,-0.99683586,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[81.494,234.479,-5.000],[0.00000000,0.08623025,-0.99627524,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[80.268,233.505,-5.000],[0.00000000,0.09296901,-0.99566900,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[80.210,233.458,-5.000],[0.00000000,0.09296901,-0.99566900,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[78.925,232.437,-5.000],[0.00000000,0.10190098,-0.99479455,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[77.678,231.370,-5.000],[0.00000000,0.11082474,-0.99383997,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[75.809,229.772,-5.000],[0.00000000,0.11082474,-0.99383997,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[75.226,229.273,-5.000],[0.00000000,0.11221372,-0.99368410,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[73.588,227.872,-3.653],[0.00000000,0.11611207,-0.99323612,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.408,225.926,-1.827],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,0.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,5.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,6.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,15.000],[0.00000000,0.12139611,-0.99260414,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_536()
    MoveL [[24.261,249.900,6.000],[0.00000000,0.27218164,-0.96224589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.261,249.900,5.000],[0.00000000,0.27218164,-0.96224589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.261,249.900,0.000],[0.00000000,0.27218164,-0.96224589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.871,249.241,-0.479],[0.00000000,0.27218164,-0.96224589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[23.481,248.581,-0.957],[0.00000000,0.27590120,-0.96118600,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[23.102,247.916,-1.436],[0.00000000,0.27961664,-0.96011173,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[22.706,247.222,-1.935],[0.00000000,0.27961664,-0.96011173,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[21.930,245.863,-2.913],[0.00000000,0.27228554,-0.96221650,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[21.114,244.529,-3.891],[0.00000000,0.26493860,-0.96426528,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.090,244.490,-3.920],[0.00000000,0.26493860,-0.96426528,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[20.250,243.116,-4.926],[0.00000000,0.25802171,-0.96613912,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[20.185,243.017,-5.000],[0.00000000,0.25751175,-0.96627517,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[19.371,241.768,-5.000],[0.00000000,0.25109156,-0.96796334,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[19.345,241.728,-5.000],[0.00000000,0.25109156,-0.96796334,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[18.440,240.340,-5.000],[0.00000000,0.24456667,-0.96963248,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[17.498,238.977,-5.000],[0.00000000,0.23803068,-0.97125764,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.471,238.937,-5.000],[0.00000000,0.23803068,-0.97125764,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[16.501,237.535,-5.000],[0.00000000,0.22893521,-0.97344166,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[15.480,236.169,-5.000],[0.00000000,0.21981970,-0.97554052,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[14.369,234.683,-5.000],[0.00000000,0.21981970,-0.97554052,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[12.237,231.832,-5.000],[0.00000000,0.20885549,-0.97794651,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.980,229.079,-5.000],[0.00000000,0.19786495,-0.98022929,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[9.848,228.919,-5.000],[0.00000000,0.19786495,-0.98022929,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[7.458,226.006,-5.000],[0.00000000,0.18807886,-0.98215393,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.404,223.695,-5.000],[0.00000000,0.18003468,-0.98366026,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[4.955,223.190,-4.577],[0.00000000,0.17827406,-0.98398087,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[3.203,221.221,-2.930],[0.00000000,0.17827406,-0.98398087,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[2.165,220.053,-1.954],[0.00000000,0.17955876,-0.98374725,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[1.132,218.880,-0.977],[0.00000000,0.18084315,-0.98351195,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,0.000],[0.00000000,0.18084315,-0.98351195,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,5.000],[0.00000000,0.18084315,-0.98351195,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,6.000],[0.00000000,0.18084315,-0.98351195,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,15.000],[0.00000000,0.18084315,-0.98351195,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_537()
    MoveL [[17.509,249.900,6.000],[0.00000000,0.26012268,-0.96557557,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.509,249.900,5.000],[0.00000000,0.26012268,-0.96557557,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.509,249.900,0.000],[0.00000000,0.26012268,-0.96557557,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.185,249.381,-0.383],[0.00000000,0.26012268,-0.96557557,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[16.860,248.862,-0.765],[0.00000000,0.26252837,-0.96492427,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[16.540,248.339,-1.148],[0.00000000,0.26493242,-0.96426698,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[16.065,247.563,-1.717],[0.00000000,0.26493242,-0.96426698,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[15.270,246.263,-2.669],[0.00000000,0.25801597,-0.96614065,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[14.438,244.988,-3.621],[0.00000000,0.25108627,-0.96796471,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[14.410,244.944,-3.654],[0.00000000,0.25108627,-0.96796471,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[13.550,243.624,-4.638],[0.00000000,0.24456177,-0.96963372,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[13.221,243.148,-5.000],[0.00000000,0.24215997,-0.97023634,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[12.654,242.329,-5.000],[0.00000000,0.23802617,-0.97125874,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[12.624,242.285,-5.000],[0.00000000,0.23802617,-0.97125874,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[11.699,240.945,-5.000],[0.00000000,0.22892586,-0.97344386,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[10.723,239.641,-5.000],[0.00000000,0.21980550,-0.97554372,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[9.651,238.207,-5.000],[0.00000000,0.21980550,-0.97554372,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[7.603,235.468,-5.000],[0.00000000,0.20884323,-0.97794913,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.434,232.824,-5.000],[0.00000000,0.19785465,-0.98023137,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[5.251,232.601,-5.000],[0.00000000,0.19785465,-0.98023137,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[4.383,231.543,-4.145],[0.00000000,0.19785465,-0.98023137,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[2.982,229.834,-2.763],[0.00000000,0.19221882,-0.98135209,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.541,228.158,-1.382],[0.00000000,0.18657664,-0.98244041,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,0.000],[0.00000000,0.18657664,-0.98244041,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,5.000],[0.00000000,0.18657664,-0.98244041,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,6.000],[0.00000000,0.18657664,-0.98244041,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,15.000],[0.00000000,0.18657664,-0.98244041,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_538()
    MoveL [[86.228,189.915,6.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.228,189.915,5.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.228,189.915,0.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.623,187.019,-1.827],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.018,184.123,-3.653],[0.00000000,0.57729860,-0.81653312,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.352,181.994,-5.000],[0.00000000,0.58026354,-0.81442877,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[87.471,181.236,-5.000],[0.00000000,0.58131777,-0.81367662,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[87.709,179.714,-5.000],[0.00000000,0.58131777,-0.81367662,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[88.294,175.980,-5.000],[0.00000000,0.59035341,-0.80714488,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.045,172.276,-5.000],[0.00000000,0.59931566,-0.80051280,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.445,170.300,-5.000],[0.00000000,0.59931566,-0.80051280,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[89.795,168.572,-5.000],[0.00000000,0.60704910,-0.79466433,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[90.212,166.858,-5.000],[0.00000000,0.61472547,-0.78874115,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[90.232,166.778,-5.000],[0.00000000,0.61472547,-0.78874115,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[90.630,165.145,-5.000],[0.00000000,0.62039763,-0.78428744,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[91.074,163.524,-5.000],[0.00000000,0.62603751,-0.77979294,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[91.096,163.445,-5.000],[0.00000000,0.62603751,-0.77979294,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[91.518,161.904,-5.000],[0.00000000,0.63217701,-0.77482400,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[91.989,160.376,-5.000],[0.00000000,0.63827707,-0.76980672,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[92.013,160.299,-5.000],[0.00000000,0.63827707,-0.76980672,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[92.461,158.849,-5.000],[0.00000000,0.64492699,-0.76424419,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[92.958,157.415,-5.000],[0.00000000,0.65152844,-0.75862421,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[92.984,157.340,-5.000],[0.00000000,0.65152844,-0.75862421,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[93.455,155.981,-5.000],[0.00000000,0.65873263,-0.75237711,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[93.978,154.640,-5.000],[0.00000000,0.66587693,-0.74606160,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[94.006,154.568,-5.000],[0.00000000,0.66587693,-0.74606160,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[94.501,153.300,-5.000],[0.00000000,0.67367793,-0.73902506,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[95.049,152.054,-5.000],[0.00000000,0.68140457,-0.73190697,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[95.079,151.985,-5.000],[0.00000000,0.68140457,-0.73190697,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[95.597,150.808,-5.000],[0.00000000,0.68984028,-0.72396160,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[96.168,149.655,-5.000],[0.00000000,0.69818334,-0.71591901,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[96.466,149.055,-5.000],[0.00000000,0.69818334,-0.71591901,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[96.740,148.503,-5.000],[0.00000000,0.70493915,-0.70926779,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[96.870,148.264,-5.000],[0.00000000,0.70790333,-0.70630933,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[97.034,147.962,-4.785],[0.00000000,0.71163159,-0.70255283,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[97.042,147.947,-4.774],[0.00000000,0.71163159,-0.70255283,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[97.328,147.422,-4.400],[0.00000000,0.71633421,-0.69775733,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[97.628,146.904,-4.027],[0.00000000,0.72100452,-0.69293036,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[97.928,146.387,-3.653],[0.00000000,0.72341633,-0.69041207,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[98.234,145.874,-3.280],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,0.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,5.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,6.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,15.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_539()
    MoveL [[80.391,189.118,6.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.391,189.118,5.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.391,189.118,0.000],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.786,186.222,-1.827],[0.00000000,0.57326538,-0.81936976,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.182,183.327,-3.653],[0.00000000,0.57730346,-0.81652968,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.515,181.198,-5.000],[0.00000000,0.58027197,-0.81442276,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[81.634,180.439,-5.000],[0.00000000,0.58132747,-0.81366969,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[81.888,178.819,-5.000],[0.00000000,0.58132747,-0.81366969,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[82.495,174.944,-5.000],[0.00000000,0.59036593,-0.80713572,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.274,171.100,-5.000],[0.00000000,0.59933095,-0.80050135,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.687,169.064,-5.000],[0.00000000,0.59933095,-0.80050135,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[84.054,167.256,-5.000],[0.00000000,0.60705942,-0.79465644,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[84.490,165.464,-5.000],[0.00000000,0.61473090,-0.78873691,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[84.508,165.390,-5.000],[0.00000000,0.61473090,-0.78873691,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[84.926,163.671,-5.000],[0.00000000,0.62040379,-0.78428256,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[85.394,161.965,-5.000],[0.00000000,0.62604441,-0.77978740,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[85.413,161.894,-5.000],[0.00000000,0.62604441,-0.77978740,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[85.862,160.259,-5.000],[0.00000000,0.63218486,-0.77481759,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[86.362,158.638,-5.000],[0.00000000,0.63828586,-0.76979943,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[86.383,158.570,-5.000],[0.00000000,0.63828586,-0.76979943,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[86.862,157.017,-5.000],[0.00000000,0.64493699,-0.76423574,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[87.394,155.482,-5.000],[0.00000000,0.65153964,-0.75861459,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[87.417,155.418,-5.000],[0.00000000,0.65153964,-0.75861459,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[87.927,153.947,-5.000],[0.00000000,0.65874538,-0.75236595,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[88.493,152.497,-5.000],[0.00000000,0.66589120,-0.74604887,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[88.517,152.436,-5.000],[0.00000000,0.66589120,-0.74604887,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[89.059,151.047,-5.000],[0.00000000,0.67369413,-0.73901030,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[89.659,149.681,-5.000],[0.00000000,0.68142267,-0.73189012,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[89.684,149.625,-5.000],[0.00000000,0.68142267,-0.73189012,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[90.259,148.316,-5.000],[0.00000000,0.68986074,-0.72394209,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[90.894,147.035,-5.000],[0.00000000,0.69820612,-0.71589679,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[91.221,146.376,-5.000],[0.00000000,0.69820612,-0.71589679,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[91.529,145.755,-5.000],[0.00000000,0.70495382,-0.70925321,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[91.811,145.238,-5.000],[0.00000000,0.71063626,-0.70355959,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[91.860,145.146,-4.935],[0.00000000,0.71163831,-0.70254603,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[91.867,145.134,-4.926],[0.00000000,0.71163831,-0.70254603,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[92.192,144.538,-4.502],[0.00000000,0.71634130,-0.69775006,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[92.532,143.950,-4.077],[0.00000000,0.72101197,-0.69292260,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[92.872,143.363,-3.653],[0.00000000,0.72342004,-0.69040817,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[93.221,142.780,-3.229],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,0.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,5.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,6.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,15.000],[0.00000000,0.72581934,-0.68788537,0.00000000],[-1,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_540()
    MoveL [[94.171,143.463,6.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.171,143.463,5.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.171,143.463,0.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[93.672,146.342,-1.827],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.173,149.222,-3.653],[0.00000000,0.58849811,-0.80849859,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.799,151.344,-5.000],[0.00000000,0.58894632,-0.80817215,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[92.665,152.100,-5.000],[0.00000000,0.58910593,-0.80805582,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[92.514,152.957,-5.000],[0.00000000,0.58910593,-0.80805582,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[91.955,156.129,-5.000],[0.00000000,0.59048055,-0.80705187,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.374,159.297,-5.000],[0.00000000,0.59185345,-0.80604559,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[91.322,159.578,-5.000],[0.00000000,0.59185345,-0.80604559,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[90.792,162.466,-5.000],[0.00000000,0.59348822,-0.80484267,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.239,165.349,-5.000],[0.00000000,0.59512055,-0.80363644,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[90.185,165.630,-5.000],[0.00000000,0.59512055,-0.80363644,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[89.686,168.231,-5.000],[0.00000000,0.59709670,-0.80216926,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.162,170.828,-5.000],[0.00000000,0.59906924,-0.80069723,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[89.105,171.110,-5.000],[0.00000000,0.59906924,-0.80069723,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[88.637,173.425,-5.000],[0.00000000,0.60150552,-0.79886864,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.141,175.734,-5.000],[0.00000000,0.60393623,-0.79703264,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[88.081,176.016,-5.000],[0.00000000,0.60393623,-0.79703264,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[87.645,178.044,-5.000],[0.00000000,0.60701323,-0.79469173,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.197,179.985,-5.000],[0.00000000,0.60996127,-0.79243123,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[87.178,180.065,-4.949],[0.00000000,0.61008115,-0.79233894,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[86.712,182.085,-3.653],[0.00000000,0.61194428,-0.79090088,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.226,184.101,-2.357],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,0.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,5.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,6.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,15.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_541()
    MoveL [[99.975,144.469,6.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.975,144.469,5.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.975,144.469,0.000],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.476,147.348,-1.827],[0.00000000,0.58788995,-0.80894091,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.977,150.228,-3.653],[0.00000000,0.58849824,-0.80849850,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.603,152.350,-5.000],[0.00000000,0.58894656,-0.80817198,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[98.469,153.106,-5.000],[0.00000000,0.58910620,-0.80805562,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[98.316,153.977,-5.000],[0.00000000,0.58910620,-0.80805562,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[97.752,157.171,-5.000],[0.00000000,0.59048090,-0.80705161,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.167,160.361,-5.000],[0.00000000,0.59185390,-0.80604526,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[97.117,160.638,-5.000],[0.00000000,0.59185390,-0.80604526,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[96.582,163.551,-5.000],[0.00000000,0.59348883,-0.80484223,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.024,166.459,-5.000],[0.00000000,0.59512132,-0.80363587,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[95.971,166.735,-5.000],[0.00000000,0.59512132,-0.80363587,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[95.466,169.368,-5.000],[0.00000000,0.59709779,-0.80216846,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.935,171.996,-5.000],[0.00000000,0.59907064,-0.80069618,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[94.880,172.270,-5.000],[0.00000000,0.59907064,-0.80069618,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[94.404,174.625,-5.000],[0.00000000,0.60150759,-0.79886708,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.900,176.974,-5.000],[0.00000000,0.60393897,-0.79703057,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[93.842,177.244,-5.000],[0.00000000,0.60393897,-0.79703057,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[93.395,179.323,-5.000],[0.00000000,0.60701750,-0.79468846,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.923,181.365,-5.000],[0.00000000,0.61004481,-0.79236691,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[92.917,181.394,-4.982],[0.00000000,0.61008695,-0.79233447,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[92.438,183.465,-3.653],[0.00000000,0.61194718,-0.79089864,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.940,185.531,-2.325],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,0.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,5.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,6.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,15.000],[0.00000000,0.61380402,-0.78945844,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_542()
    MoveL [[191.755,150.293,6.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.755,150.293,5.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.755,150.293,0.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.831,154.671,-2.737],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.895,158.291,-5.000],[0.00000000,0.44493003,-0.89556533,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.908,159.050,-5.000],[0.00000000,0.44479421,-0.89563280,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[192.000,163.429,-5.000],[0.00000000,0.44401028,-0.89602169,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.183,172.156,-5.000],[0.00000000,0.44401028,-0.89602169,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.308,178.155,-5.000],[0.00000000,0.44238438,-0.89682554,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.478,184.152,-5.000],[0.00000000,0.44075703,-0.89762645,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.666,190.810,-5.000],[0.00000000,0.44075703,-0.89762645,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.835,196.808,-5.000],[0.00000000,0.43904744,-0.89846388,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.050,202.804,-5.000],[0.00000000,0.43733626,-0.89929806,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.331,210.633,-5.000],[0.00000000,0.43733626,-0.89929806,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.487,215.010,-5.000],[0.00000000,0.43644793,-0.89972952,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[193.518,215.768,-5.000],[0.00000000,0.43629394,-0.89980420,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[193.662,219.386,-2.737],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,0.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,5.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,6.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,15.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_543()
    MoveL [[198.877,147.608,6.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.877,147.608,5.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.877,147.608,0.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.976,153.267,-3.537],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.017,155.607,-5.000],[0.00000000,0.44525373,-0.89540444,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.075,158.925,-5.000],[0.00000000,0.44479423,-0.89563279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.194,164.583,-5.000],[0.00000000,0.44401033,-0.89602167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.349,171.980,-5.000],[0.00000000,0.44401033,-0.89602167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.474,177.979,-5.000],[0.00000000,0.44238444,-0.89682552,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.644,183.976,-5.000],[0.00000000,0.44075709,-0.89762642,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.830,190.581,-5.000],[0.00000000,0.44075709,-0.89762642,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.999,196.579,-5.000],[0.00000000,0.43904750,-0.89846385,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.214,202.575,-5.000],[0.00000000,0.43733633,-0.89929802,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.447,209.069,-5.000],[0.00000000,0.43733633,-0.89929802,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.650,214.725,-5.000],[0.00000000,0.43644797,-0.89972950,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.782,218.041,-5.000],[0.00000000,0.43592687,-0.89998209,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.875,220.380,-3.537],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,0.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,5.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,6.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,15.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_544()
    MoveL [[206.089,150.042,6.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.089,150.042,5.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.089,150.042,0.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.166,154.421,-2.737],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.229,158.041,-5.000],[0.00000000,0.44493008,-0.89556531,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.242,158.800,-5.000],[0.00000000,0.44479426,-0.89563277,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.334,163.178,-5.000],[0.00000000,0.44401038,-0.89602164,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.515,171.804,-5.000],[0.00000000,0.44401038,-0.89602164,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.641,177.803,-5.000],[0.00000000,0.44238449,-0.89682549,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.810,183.801,-5.000],[0.00000000,0.44075715,-0.89762639,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.995,190.352,-5.000],[0.00000000,0.44075715,-0.89762639,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.164,196.350,-5.000],[0.00000000,0.43904757,-0.89846382,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.379,202.346,-5.000],[0.00000000,0.43733639,-0.89929799,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.656,210.063,-5.000],[0.00000000,0.43733639,-0.89929799,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.813,214.440,-5.000],[0.00000000,0.43644800,-0.89972948,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.843,215.198,-5.000],[0.00000000,0.43629399,-0.89980417,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.987,218.816,-2.737],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,0.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,5.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,6.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,15.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_545()
    MoveL [[208.289,231.288,6.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.289,231.288,5.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.289,231.288,0.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.364,235.238,-2.536],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.957,236.979,-3.653],[0.00000000,0.60759330,-0.79424831,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.582,238.726,-4.770],[0.00000000,0.60394800,-0.79702372,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[206.505,239.086,-5.000],[0.00000000,0.60282356,-0.79787452,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[206.206,240.474,-5.000],[0.00000000,0.59846701,-0.80114745,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[205.919,242.020,-5.000],[0.00000000,0.59362308,-0.80474321,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[205.879,242.231,-4.865],[0.00000000,0.59295786,-0.80523349,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[205.817,242.566,-4.653],[0.00000000,0.59295786,-0.80523349,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[205.427,244.657,-3.323],[0.00000000,0.58903507,-0.80810748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.079,246.756,-1.994],[0.00000000,0.58509834,-0.81096235,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.646,249.358,-0.345],[0.00000000,0.58509834,-0.81096235,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[204.616,249.540,-0.230],[0.00000000,0.59212710,-0.80584459,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[204.579,249.720,-0.115],[0.00000000,0.59911110,-0.80066590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,0.000],[0.00000000,0.59911110,-0.80066590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,5.000],[0.00000000,0.59911110,-0.80066590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,6.000],[0.00000000,0.59911110,-0.80066590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,15.000],[0.00000000,0.59911110,-0.80066590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_546()
    MoveL [[214.025,232.630,6.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.025,232.630,5.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.025,232.630,0.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[213.078,236.676,-2.597],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.693,238.321,-3.653],[0.00000000,0.60757422,-0.79426291,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.338,239.973,-4.709],[0.00000000,0.60390970,-0.79705274,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[212.241,240.428,-5.000],[0.00000000,0.60240511,-0.79819051,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[211.984,241.624,-5.000],[0.00000000,0.59844147,-0.80116653,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[211.909,242.023,-5.000],[0.00000000,0.59712353,-0.80214930,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[211.674,243.285,-4.198],[0.00000000,0.59294522,-0.80524280,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[211.607,243.650,-3.966],[0.00000000,0.59294522,-0.80524280,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[211.229,245.675,-2.679],[0.00000000,0.58979874,-0.80755028,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.884,247.706,-1.391],[0.00000000,0.58664327,-0.80984546,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,0.000],[0.00000000,0.58664327,-0.80984546,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,5.000],[0.00000000,0.58664327,-0.80984546,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,6.000],[0.00000000,0.58664327,-0.80984546,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,15.000],[0.00000000,0.58664327,-0.80984546,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_547()
    MoveL [[189.157,233.463,6.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.157,233.463,5.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.157,233.463,0.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.577,229.063,-2.763],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.917,225.499,-5.000],[0.00000000,0.50635507,-0.86232508,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[189.989,224.744,-5.000],[0.00000000,0.50869797,-0.86094505,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[190.329,222.601,-5.000],[0.00000000,0.52387791,-0.85179337,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.669,220.459,-5.000],[0.00000000,0.53877821,-0.84244765,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[190.720,220.138,-5.000],[0.00000000,0.54000870,-0.84165944,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.349,216.174,-5.000],[0.00000000,0.55778734,-0.82998390,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.033,212.219,-5.000],[0.00000000,0.57614351,-0.81734855,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[192.088,211.900,-5.000],[0.00000000,0.57737137,-0.81648166,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[192.716,208.265,-5.000],[0.00000000,0.59439469,-0.80417346,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.404,204.641,-5.000],[0.00000000,0.61207222,-0.79080187,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[193.464,204.323,-5.000],[0.00000000,0.61331193,-0.78984079,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[194.092,201.016,-5.000],[0.00000000,0.62983092,-0.77673226,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.784,197.723,-5.000],[0.00000000,0.64706255,-0.76243692,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[194.850,197.408,-5.000],[0.00000000,0.64832684,-0.76136214,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[195.476,194.429,-5.000],[0.00000000,0.66457748,-0.74721936,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.173,191.465,-5.000],[0.00000000,0.68158396,-0.73173992,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[196.246,191.155,-5.000],[0.00000000,0.68288430,-0.73052654,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[196.869,188.502,-5.000],[0.00000000,0.69911631,-0.71500797,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.516,186.071,-5.000],[0.00000000,0.71483805,-0.69929004,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[197.570,185.869,-4.869],[0.00000000,0.71612968,-0.69796724,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[197.620,185.683,-4.749],[0.00000000,0.71695013,-0.69712445,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[198.271,183.235,-3.166],[0.00000000,0.71360566,-0.70054762,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.723,180.743,-1.583],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,0.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,5.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,6.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,15.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_548()
    MoveL [[196.050,236.692,6.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.050,236.692,5.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.050,236.692,0.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.716,229.708,-4.385],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[196.810,228.728,-5.000],[0.00000000,0.49545746,-0.86863220,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[197.125,225.425,-5.000],[0.00000000,0.49614039,-0.86824231,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.551,221.144,-5.000],[0.00000000,0.51408292,-0.85774049,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.584,220.817,-5.000],[0.00000000,0.51535860,-0.85697463,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.977,216.863,-5.000],[0.00000000,0.53244833,-0.84646251,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.407,212.913,-5.000],[0.00000000,0.55019376,-0.83503702,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[198.443,212.587,-5.000],[0.00000000,0.55147525,-0.83419125,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[198.837,208.963,-5.000],[0.00000000,0.56771154,-0.82322755,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.271,205.343,-5.000],[0.00000000,0.58469640,-0.81125219,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[199.310,205.018,-5.000],[0.00000000,0.58600113,-0.81031024,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[199.704,201.724,-5.000],[0.00000000,0.60161335,-0.79878744,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.142,198.435,-5.000],[0.00000000,0.61805455,-0.78613521,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[200.185,198.111,-5.000],[0.00000000,0.61939944,-0.78507600,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[200.579,195.146,-5.000],[0.00000000,0.63459616,-0.77284392,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.020,192.188,-5.000],[0.00000000,0.65069566,-0.75933864,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[201.068,191.866,-5.000],[0.00000000,0.65209849,-0.75813426,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[201.461,189.230,-5.000],[0.00000000,0.66709513,-0.74497254,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.905,186.602,-5.000],[0.00000000,0.68306414,-0.73035839,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[202.107,185.409,-5.000],[0.00000000,0.68952705,-0.72425993,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[202.350,183.975,-4.091],[0.00000000,0.69720128,-0.71687543,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[202.825,181.353,-2.425],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,0.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,5.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,6.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,15.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_549()
    MoveL [[203.429,234.825,6.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.429,234.825,5.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.429,234.825,0.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.854,230.367,-2.799],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.189,226.862,-5.000],[0.00000000,0.48543012,-0.87427547,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.261,226.106,-5.000],[0.00000000,0.48330426,-0.87545245,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.433,221.829,-5.000],[0.00000000,0.48860732,-0.87250380,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[204.447,221.499,-5.000],[0.00000000,0.48991922,-0.87176783,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[204.606,217.553,-5.000],[0.00000000,0.50623352,-0.86239644,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.782,213.607,-5.000],[0.00000000,0.52327040,-0.85216670,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[204.797,213.277,-5.000],[0.00000000,0.52459522,-0.85135178,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[204.958,209.661,-5.000],[0.00000000,0.53992860,-0.84171082,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.137,206.046,-5.000],[0.00000000,0.55609156,-0.83112104,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.154,205.716,-5.000],[0.00000000,0.55744919,-0.83021106,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.317,202.431,-5.000],[0.00000000,0.57199549,-0.82025676,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.499,199.147,-5.000],[0.00000000,0.58747094,-0.80924526,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.517,198.818,-5.000],[0.00000000,0.58888196,-0.80821905,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.682,195.864,-5.000],[0.00000000,0.60279954,-0.79789267,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.867,192.911,-5.000],[0.00000000,0.61774689,-0.78637700,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.888,192.581,-5.000],[0.00000000,0.61923460,-0.78520603,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[206.052,189.958,-5.000],[0.00000000,0.63266564,-0.77442507,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.219,187.642,-5.000],[0.00000000,0.64555387,-0.76371474,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[206.241,187.336,-4.808],[0.00000000,0.64723488,-0.76229064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[206.247,187.241,-4.749],[0.00000000,0.64769761,-0.76189750,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[206.338,185.978,-3.957],[0.00000000,0.66391115,-0.74781147,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[206.429,184.715,-3.166],[0.00000000,0.67979772,-0.73339966,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[206.655,183.469,-2.374],[0.00000000,0.68961358,-0.72417754,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[206.881,182.223,-1.583],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,0.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,5.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,6.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,15.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_550()
    MoveL [[204.510,210.296,6.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.510,210.296,5.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.510,210.296,0.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.414,207.375,-1.827],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.319,204.454,-3.653],[0.00000000,0.50204684,-0.86484043,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.245,202.300,-5.000],[0.00000000,0.50183099,-0.86496570,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.219,201.533,-5.000],[0.00000000,0.50175410,-0.86501030,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.146,199.380,-5.000],[0.00000000,0.50175410,-0.86501030,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.994,194.931,-5.000],[0.00000000,0.50110669,-0.86538551,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.829,190.481,-5.000],[0.00000000,0.50045900,-0.86576024,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[203.818,190.170,-5.000],[0.00000000,0.50045900,-0.86576024,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[203.664,186.032,-5.000],[0.00000000,0.49971301,-0.86619103,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.497,181.895,-5.000],[0.00000000,0.49896665,-0.86662119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[203.484,181.584,-5.000],[0.00000000,0.49896665,-0.86662119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[203.329,177.758,-5.000],[0.00000000,0.49809774,-0.86712089,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.159,173.933,-5.000],[0.00000000,0.49722834,-0.86761972,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[203.145,173.622,-5.000],[0.00000000,0.49722834,-0.86761972,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[202.988,170.109,-5.000],[0.00000000,0.49620344,-0.86820628,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.815,166.595,-5.000],[0.00000000,0.49517786,-0.86879163,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[202.800,166.285,-5.000],[0.00000000,0.49517786,-0.86879163,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[202.642,163.082,-5.000],[0.00000000,0.49395091,-0.86948979,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.466,159.881,-5.000],[0.00000000,0.49272298,-0.87018622,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.451,159.597,-5.000],[0.00000000,0.49272298,-0.87018622,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.409,158.831,-5.000],[0.00000000,0.49253683,-0.87029160,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[202.290,156.679,-3.653],[0.00000000,0.49201409,-0.87058723,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.121,153.761,-1.827],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,0.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,5.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,6.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,15.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_551()
    MoveL [[198.622,210.488,6.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.622,210.488,5.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.622,210.488,0.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.527,207.567,-1.827],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.431,204.646,-3.653],[0.00000000,0.50204686,-0.86484042,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.358,202.493,-5.000],[0.00000000,0.50183102,-0.86496568,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[198.332,201.725,-5.000],[0.00000000,0.50175414,-0.86501028,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[198.259,199.580,-5.000],[0.00000000,0.50175414,-0.86501028,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.107,195.140,-5.000],[0.00000000,0.50110673,-0.86538549,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.943,190.700,-5.000],[0.00000000,0.50045905,-0.86576021,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.931,190.387,-5.000],[0.00000000,0.50045905,-0.86576021,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.778,186.260,-5.000],[0.00000000,0.49971308,-0.86619099,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.611,182.134,-5.000],[0.00000000,0.49896673,-0.86662114,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.598,181.821,-5.000],[0.00000000,0.49896673,-0.86662114,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.444,178.008,-5.000],[0.00000000,0.49809785,-0.86712083,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.274,174.196,-5.000],[0.00000000,0.49722846,-0.86761965,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.260,173.883,-5.000],[0.00000000,0.49722846,-0.86761965,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[197.104,170.384,-5.000],[0.00000000,0.49620362,-0.86820618,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.932,166.886,-5.000],[0.00000000,0.49517807,-0.86879150,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[196.916,166.572,-5.000],[0.00000000,0.49517807,-0.86879150,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[196.759,163.388,-5.000],[0.00000000,0.49395121,-0.86948962,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.585,160.205,-5.000],[0.00000000,0.49272336,-0.87018601,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[196.570,159.939,-5.000],[0.00000000,0.49272336,-0.87018601,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[196.528,159.173,-5.000],[0.00000000,0.49253716,-0.87029142,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[196.410,157.021,-3.653],[0.00000000,0.49201428,-0.87058713,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.240,154.104,-1.827],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,0.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,5.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,6.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,15.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_552()
    MoveL [[249.900,115.799,6.000],[0.00000000,0.20855117,0.97801146,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,115.799,5.000],[0.00000000,0.20855117,0.97801146,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,115.799,0.000],[0.00000000,0.20855117,0.97801146,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.108,115.485,-3.001],[0.00000000,0.20855117,0.97801146,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.917,115.277,-5.000],[0.00000000,0.20692670,0.97835645,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[240.317,115.172,-5.000],[0.00000000,0.20611180,0.97852845,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[235.528,114.811,-5.000],[0.00000000,0.20367115,0.97903936,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[235.027,114.773,-5.000],[0.00000000,0.20367115,0.97903936,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[229.737,114.374,-5.000],[0.00000000,0.20139873,0.97950934,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.452,113.926,-5.000],[0.00000000,0.19912523,0.97997405,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.348,113.663,-5.000],[0.00000000,0.19912523,0.97997405,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[220.583,113.598,-5.000],[0.00000000,0.19885446,0.98002903,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[218.436,113.416,-3.653],[0.00000000,0.19809418,0.98018299,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.525,113.157,-1.827],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,0.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,5.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,6.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,15.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_553()
    MoveL [[249.900,121.700,6.000],[0.00000000,0.17256625,0.98499791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,121.700,5.000],[0.00000000,0.17256625,0.98499791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,121.700,0.000],[0.00000000,0.17256625,0.98499791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.864,121.695,-0.023],[0.00000000,0.17256625,0.98499791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[249.827,121.690,-0.046],[0.00000000,0.19075610,0.98163746,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[249.791,121.688,-0.069],[0.00000000,0.20888068,0.97794113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[244.866,121.369,-3.153],[0.00000000,0.20888068,0.97794113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.917,121.178,-5.000],[0.00000000,0.20733367,0.97827029,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.904,121.048,-5.000],[0.00000000,0.20627688,0.97849366,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.946,120.674,-5.000],[0.00000000,0.20367161,0.97903926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[234.585,120.647,-5.000],[0.00000000,0.20367161,0.97903926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[229.266,120.246,-5.000],[0.00000000,0.20139912,0.97950926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.952,119.795,-5.000],[0.00000000,0.19912554,0.97997399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.826,119.531,-5.000],[0.00000000,0.19912554,0.97997399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[220.061,119.466,-5.000],[0.00000000,0.19885472,0.98002898,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[217.914,119.284,-3.653],[0.00000000,0.19809434,0.98018296,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.003,119.025,-1.827],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,0.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,5.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,6.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,15.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_554()
    MoveL [[132.229,0.100,6.000],[0.00000000,0.24036458,0.97068268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.229,0.100,5.000],[0.00000000,0.24036458,0.97068268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.229,0.100,0.000],[0.00000000,0.24036458,0.97068268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.24036458,0.97068268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.21524880,0.97655924,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.18998981,0.98178606,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.16460442,0.98635966,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.13910951,0.99027700,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.11352204,0.99353548,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.08785904,0.99613292,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.06213759,0.99806759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.03637479,0.99933822,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.01058780,0.99994395,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.01520624,-0.99988438,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.04099017,-0.99915955,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.06674682,-0.99776994,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.09245906,-0.99571649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.11810979,-0.99300054,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.14368193,-0.98962392,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.16915848,-0.98558886,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.19452248,-0.98089806,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.21975706,-0.97555463,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.24484542,-0.96956213,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.26977088,-0.96292454,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.29451685,-0.95564629,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.31906687,-0.94773220,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.34340460,-0.93918756,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.36751386,-0.93001805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.39137859,-0.92022975,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.41498292,-0.90982920,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.43831116,-0.89882330,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.46134776,-0.88721939,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.48407742,-0.87502517,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.50648500,-0.86224877,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.358,5.636,-3.462],[0.00000000,0.50648500,-0.86224877,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.415,8.097,-5.000],[0.00000000,0.50555324,-0.86279541,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.486,11.172,-5.000],[0.00000000,0.50438786,-0.86347721,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.668,16.707,-5.000],[0.00000000,0.50228775,-0.86470054,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.761,19.540,-5.000],[0.00000000,0.50228775,-0.86470054,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.786,20.307,-5.000],[0.00000000,0.50201534,-0.86485871,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.857,22.461,-3.653],[0.00000000,0.50125031,-0.86530233,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.967,25.381,-1.827],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,0.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,5.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,6.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,15.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_555()
    MoveL [[138.121,0.100,6.000],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.121,0.100,5.000],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.121,0.100,0.000],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.248,5.554,-3.410],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.307,8.098,-5.000],[0.00000000,0.50546963,-0.86284439,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.374,11.008,-5.000],[0.00000000,0.50436335,-0.86349152,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.553,16.460,-5.000],[0.00000000,0.50228766,-0.86470059,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.647,19.318,-5.000],[0.00000000,0.50228766,-0.86470059,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.673,20.085,-5.000],[0.00000000,0.50201527,-0.86485875,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.743,22.239,-3.653],[0.00000000,0.50125027,-0.86530235,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.853,25.160,-1.827],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,0.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,5.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,6.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,15.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_556()
    MoveL [[138.661,30.048,6.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.661,30.048,5.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.661,30.048,0.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.080,34.362,-3.440],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[142.292,34.629,-3.653],[0.00000000,0.21105825,-0.97747349,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[142.498,34.901,-3.867],[0.00000000,0.21601984,-0.97638897,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[142.705,35.173,-4.080],[0.00000000,0.22545931,-0.97425259,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[142.901,35.453,-4.294],[0.00000000,0.23487766,-0.97202494,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[142.910,35.466,-4.304],[0.00000000,0.23487766,-0.97202494,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.115,35.759,-4.527],[0.00000000,0.24371151,-0.96984777,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[143.310,36.059,-4.750],[0.00000000,0.25252520,-0.96759032,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.318,36.073,-4.761],[0.00000000,0.25252520,-0.96759032,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.522,36.386,-4.994],[0.00000000,0.26078570,-0.96539672,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.526,36.394,-5.000],[0.00000000,0.26098794,-0.96534206,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.714,36.707,-5.000],[0.00000000,0.26902716,-0.96313259,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.723,36.721,-5.000],[0.00000000,0.26902716,-0.96313259,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.924,37.056,-5.000],[0.00000000,0.27674837,-0.96094242,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[144.114,37.397,-5.000],[0.00000000,0.28445176,-0.95869036,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[144.122,37.412,-5.000],[0.00000000,0.28445176,-0.95869036,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[144.321,37.768,-5.000],[0.00000000,0.29166831,-0.95651952,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[144.508,38.130,-5.000],[0.00000000,0.29886830,-0.95429437,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[144.516,38.146,-5.000],[0.00000000,0.29886830,-0.95429437,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[144.712,38.523,-5.000],[0.00000000,0.30561447,-0.95215534,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[144.897,38.906,-5.000],[0.00000000,0.31234533,-0.94996863,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[144.904,38.921,-5.000],[0.00000000,0.31234533,-0.94996863,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[145.097,39.320,-5.000],[0.00000000,0.31865438,-0.94787097,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[145.278,39.723,-5.000],[0.00000000,0.32494935,-0.94573142,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[145.286,39.739,-5.000],[0.00000000,0.32494935,-0.94573142,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[145.475,40.159,-5.000],[0.00000000,0.33367627,-0.94268773,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[145.648,40.585,-5.000],[0.00000000,0.34237468,-0.93956350,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[145.842,41.061,-5.000],[0.00000000,0.34237468,-0.93956350,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[146.209,41.963,-5.000],[0.00000000,0.35275276,-0.93571657,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[146.536,42.881,-5.000],[0.00000000,0.36308762,-0.93175500,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[146.560,42.949,-5.000],[0.00000000,0.36308762,-0.93175500,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[146.911,43.935,-5.000],[0.00000000,0.37223012,-0.92814047,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[147.223,44.934,-5.000],[0.00000000,0.38133664,-0.92443624,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[147.245,45.004,-5.000],[0.00000000,0.38133664,-0.92443624,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[147.579,46.073,-5.000],[0.00000000,0.38942415,-0.92105854,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[147.875,47.152,-5.000],[0.00000000,0.39748175,-0.91761008,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[147.895,47.224,-5.000],[0.00000000,0.39748175,-0.91761008,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[148.211,48.375,-5.000],[0.00000000,0.40466732,-0.91446397,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[148.491,49.536,-5.000],[0.00000000,0.41182799,-0.91126160,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[148.508,49.609,-5.000],[0.00000000,0.41182799,-0.91126160,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[148.805,50.842,-5.000],[0.00000000,0.41824046,-0.90833635,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[148.915,51.363,-5.000],[0.00000000,0.42092564,-0.90709515,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[149.067,52.083,-4.540],[0.00000000,0.42463215,-0.90536597,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[149.083,52.157,-4.493],[0.00000000,0.42463215,-0.90536597,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[149.361,53.471,-3.653],[0.00000000,0.42757876,-0.90397810,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[149.621,54.789,-2.813],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,0.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,5.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,6.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,15.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_557()
    MoveL [[143.278,26.390,6.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.278,26.390,5.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.278,26.390,0.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.623,30.611,-3.366],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[146.908,30.971,-3.653],[0.00000000,0.21103602,-0.97747828,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[147.186,31.336,-3.940],[0.00000000,0.21597545,-0.97639879,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[147.464,31.702,-4.227],[0.00000000,0.22541788,-0.97426217,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[147.727,32.078,-4.514],[0.00000000,0.23483918,-0.97203424,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[147.733,32.085,-4.520],[0.00000000,0.23483918,-0.97203424,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[148.001,32.468,-4.812],[0.00000000,0.24367575,-0.96985676,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[148.165,32.721,-5.000],[0.00000000,0.24934028,-0.96841594,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[148.256,32.861,-5.000],[0.00000000,0.25249214,-0.96759895,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[148.261,32.869,-5.000],[0.00000000,0.25249214,-0.96759895,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[148.521,33.270,-5.000],[0.00000000,0.26075507,-0.96540499,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[148.767,33.680,-5.000],[0.00000000,0.26899893,-0.96314047,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[148.772,33.689,-5.000],[0.00000000,0.26899893,-0.96314047,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[149.023,34.107,-5.000],[0.00000000,0.27672227,-0.96094994,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[149.261,34.534,-5.000],[0.00000000,0.28442778,-0.95869747,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[149.266,34.544,-5.000],[0.00000000,0.28442778,-0.95869747,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[149.509,34.980,-5.000],[0.00000000,0.29164617,-0.95652627,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[149.739,35.423,-5.000],[0.00000000,0.29884799,-0.95430073,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[149.745,35.433,-5.000],[0.00000000,0.29884799,-0.95430073,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[149.980,35.887,-5.000],[0.00000000,0.30559574,-0.95216135,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[150.202,36.347,-5.000],[0.00000000,0.31232817,-0.94997427,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[150.207,36.358,-5.000],[0.00000000,0.31232817,-0.94997427,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[150.435,36.829,-5.000],[0.00000000,0.31863857,-0.94787629,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[150.650,37.306,-5.000],[0.00000000,0.32493487,-0.94573639,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[150.655,37.318,-5.000],[0.00000000,0.32493487,-0.94573639,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[150.876,37.807,-5.000],[0.00000000,0.33364652,-0.94269826,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[151.078,38.303,-5.000],[0.00000000,0.34232976,-0.93957987,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[151.295,38.837,-5.000],[0.00000000,0.34232976,-0.93957987,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[151.714,39.868,-5.000],[0.00000000,0.35271430,-0.93573106,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[152.088,40.916,-5.000],[0.00000000,0.36305558,-0.93176748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.107,40.969,-5.000],[0.00000000,0.36305558,-0.93176748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.499,42.071,-5.000],[0.00000000,0.37220263,-0.92815150,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[152.848,43.187,-5.000],[0.00000000,0.38131366,-0.92444572,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.866,43.244,-5.000],[0.00000000,0.38131366,-0.92444572,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[153.232,44.417,-5.000],[0.00000000,0.38940438,-0.92106690,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[153.558,45.603,-5.000],[0.00000000,0.39746515,-0.91761727,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[153.574,45.663,-5.000],[0.00000000,0.39746515,-0.91761727,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[153.916,46.908,-5.000],[0.00000000,0.40465298,-0.91447032,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[154.219,48.164,-5.000],[0.00000000,0.41181589,-0.91126707,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[154.234,48.227,-5.000],[0.00000000,0.41181589,-0.91126707,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[154.551,49.545,-5.000],[0.00000000,0.41822996,-0.90834118,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[154.694,50.220,-5.000],[0.00000000,0.42148592,-0.90683495,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[154.832,50.872,-4.584],[0.00000000,0.42462325,-0.90537014,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[154.845,50.937,-4.542],[0.00000000,0.42462325,-0.90537014,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[155.139,52.329,-3.653],[0.00000000,0.42757431,-0.90398020,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[155.415,53.724,-2.764],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,0.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,5.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,6.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,15.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_558()
    MoveL [[171.075,57.882,6.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.075,57.882,5.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.075,57.882,0.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.177,53.476,-3.051],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[173.592,52.607,-3.653],[0.00000000,0.68877830,-0.72497204,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[173.987,51.729,-4.255],[0.00000000,0.68482093,-0.72871139,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[174.383,50.851,-4.857],[0.00000000,0.67749841,-0.73552424,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[174.469,50.638,-5.000],[0.00000000,0.67574927,-0.73713155,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[174.743,49.957,-5.000],[0.00000000,0.67010811,-0.74226351,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[174.768,49.897,-5.000],[0.00000000,0.67010811,-0.74226351,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[175.152,48.944,-5.000],[0.00000000,0.66342211,-0.74824535,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[175.502,47.978,-5.000],[0.00000000,0.65668271,-0.75416697,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[175.524,47.917,-5.000],[0.00000000,0.65668271,-0.75416697,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[175.897,46.889,-5.000],[0.00000000,0.65057338,-0.75944340,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[176.235,45.850,-5.000],[0.00000000,0.64442165,-0.76467035,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[176.256,45.787,-5.000],[0.00000000,0.64442165,-0.76467035,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[176.615,44.685,-5.000],[0.00000000,0.63883192,-0.76934634,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[176.942,43.573,-5.000],[0.00000000,0.63320826,-0.77398146,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[176.961,43.510,-5.000],[0.00000000,0.63320826,-0.77398146,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[177.307,42.334,-5.000],[0.00000000,0.62808528,-0.77814451,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[177.621,41.150,-5.000],[0.00000000,0.62293493,-0.78227366,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[177.639,41.085,-5.000],[0.00000000,0.62293493,-0.78227366,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[177.970,39.836,-5.000],[0.00000000,0.61602629,-0.78772559,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[178.258,38.576,-5.000],[0.00000000,0.60906994,-0.79311652,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[178.591,37.119,-5.000],[0.00000000,0.60906994,-0.79311652,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.211,34.403,-5.000],[0.00000000,0.60109373,-0.79917853,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.722,31.663,-5.000],[0.00000000,0.59305719,-0.80516034,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[179.772,31.396,-5.000],[0.00000000,0.59305719,-0.80516034,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[180.332,28.390,-5.000],[0.00000000,0.58622729,-0.81014663,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.791,25.366,-5.000],[0.00000000,0.57935547,-0.81507499,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[180.893,24.691,-5.000],[0.00000000,0.57935547,-0.81507499,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[181.008,23.932,-5.000],[0.00000000,0.57855345,-0.81564447,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[181.332,21.802,-3.653],[0.00000000,0.57629881,-0.81723906,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.727,18.906,-1.827],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,0.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,5.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,6.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,15.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_559()
    MoveL [[176.391,60.419,6.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[176.391,60.419,5.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[176.391,60.419,0.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[178.440,56.125,-2.973],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[178.908,55.143,-3.653],[0.00000000,0.68879134,-0.72495964,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[179.355,54.152,-4.333],[0.00000000,0.68484715,-0.72868675,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[179.794,53.179,-5.000],[0.00000000,0.67765954,-0.73537579,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[179.802,53.160,-5.000],[0.00000000,0.67752142,-0.73550304,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[180.209,52.151,-5.000],[0.00000000,0.67012785,-0.74224569,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[180.228,52.104,-5.000],[0.00000000,0.67012785,-0.74224569,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[180.655,51.047,-5.000],[0.00000000,0.66343944,-0.74822999,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[181.043,49.976,-5.000],[0.00000000,0.65669759,-0.75415401,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[181.061,49.925,-5.000],[0.00000000,0.65669759,-0.75415401,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[181.467,48.803,-5.000],[0.00000000,0.65058646,-0.75943219,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[181.837,47.669,-5.000],[0.00000000,0.64443291,-0.76466086,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[181.855,47.615,-5.000],[0.00000000,0.64443291,-0.76466086,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[182.242,46.428,-5.000],[0.00000000,0.63884184,-0.76933809,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[182.595,45.229,-5.000],[0.00000000,0.63321683,-0.77397445,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[182.611,45.174,-5.000],[0.00000000,0.63321683,-0.77397445,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[182.980,43.920,-5.000],[0.00000000,0.62809285,-0.77813840,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[183.316,42.656,-5.000],[0.00000000,0.62294149,-0.78226843,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[183.331,42.599,-5.000],[0.00000000,0.62294149,-0.78226843,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[183.682,41.278,-5.000],[0.00000000,0.61603846,-0.78771608,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[183.986,39.946,-5.000],[0.00000000,0.60908779,-0.79310281,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[184.331,38.436,-5.000],[0.00000000,0.60908779,-0.79310281,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[184.980,35.594,-5.000],[0.00000000,0.60110813,-0.79916770,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.515,32.727,-5.000],[0.00000000,0.59306810,-0.80515230,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[185.560,32.481,-5.000],[0.00000000,0.59306810,-0.80515230,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[186.141,29.368,-5.000],[0.00000000,0.58623618,-0.81014020,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.616,26.237,-5.000],[0.00000000,0.57936231,-0.81507013,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.730,25.488,-5.000],[0.00000000,0.57936231,-0.81507013,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.845,24.729,-5.000],[0.00000000,0.57855940,-0.81564025,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[187.168,22.598,-3.653],[0.00000000,0.57630224,-0.81723664,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.563,19.702,-1.827],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,0.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,5.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,6.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,15.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_560()
    MoveL [[183.599,6.855,6.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.599,6.855,5.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.599,6.855,0.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.403,8.783,-1.827],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.207,10.712,-3.653],[0.00000000,0.82006546,-0.57226973,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.624,12.174,-5.000],[0.00000000,0.81740333,-0.57606579,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[177.060,12.694,-5.000],[0.00000000,0.81645085,-0.57741493,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[176.282,13.413,-5.000],[0.00000000,0.81645085,-0.57741493,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[173.357,16.114,-5.000],[0.00000000,0.81002188,-0.58639965,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.554,18.942,-5.000],[0.00000000,0.80349404,-0.59531280,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[170.315,19.182,-5.000],[0.00000000,0.80349404,-0.59531280,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[167.274,22.251,-5.000],[0.00000000,0.79789014,-0.60280289,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.350,25.431,-5.000],[0.00000000,0.79221642,-0.61024023,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[164.114,25.687,-5.000],[0.00000000,0.79221642,-0.61024023,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[160.954,29.124,-5.000],[0.00000000,0.78730822,-0.61655962,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.905,32.659,-5.000],[0.00000000,0.78234961,-0.62283954,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.300,34.520,-5.000],[0.00000000,0.78234961,-0.62283954,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[155.799,35.102,-5.000],[0.00000000,0.78176391,-0.62357453,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.392,36.734,-3.653],[0.00000000,0.78011588,-0.62563505,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.515,38.974,-1.827],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,0.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,5.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,6.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,15.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_561()
    MoveL [[187.486,11.282,6.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.486,11.282,5.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.486,11.282,0.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.289,13.210,-1.827],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.093,15.138,-3.653],[0.00000000,0.82005992,-0.57227767,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.510,16.600,-5.000],[0.00000000,0.81739364,-0.57607954,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[180.946,17.121,-5.000],[0.00000000,0.81643968,-0.57743074,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[180.273,17.743,-5.000],[0.00000000,0.81643968,-0.57743074,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[177.452,20.348,-5.000],[0.00000000,0.81001274,-0.58641228,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.749,23.075,-5.000],[0.00000000,0.80348700,-0.59532230,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[174.495,23.332,-5.000],[0.00000000,0.80348700,-0.59532230,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[171.538,26.315,-5.000],[0.00000000,0.79788434,-0.60281057,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.694,29.408,-5.000],[0.00000000,0.79221189,-0.61024612,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[168.447,29.677,-5.000],[0.00000000,0.79221189,-0.61024612,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[165.355,33.039,-5.000],[0.00000000,0.78730446,-0.61656443,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.373,36.497,-5.000],[0.00000000,0.78234663,-0.62284328,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.816,38.303,-5.000],[0.00000000,0.78234663,-0.62284328,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.315,38.884,-5.000],[0.00000000,0.78176132,-0.62357777,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[158.908,40.516,-3.653],[0.00000000,0.78011438,-0.62563691,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.031,42.757,-1.827],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,0.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,5.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,6.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,15.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_562()
    MoveL [[154.804,43.994,6.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.804,43.994,5.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.804,43.994,0.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[157.247,42.391,-1.827],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.691,40.788,-3.653],[0.00000000,0.86182428,-0.50720697,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.498,39.614,-5.000],[0.00000000,0.86224064,-0.50649884,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[162.141,39.195,-5.000],[0.00000000,0.86238881,-0.50624652,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[163.471,38.331,-5.000],[0.00000000,0.86238881,-0.50624652,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[166.663,36.258,-5.000],[0.00000000,0.86366852,-0.50406020,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.876,34.216,-5.000],[0.00000000,0.86494269,-0.50187065,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[170.173,34.028,-5.000],[0.00000000,0.86494269,-0.50187065,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[173.088,32.175,-5.000],[0.00000000,0.86646501,-0.49923781,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.027,30.358,-5.000],[0.00000000,0.86797931,-0.49660035,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[176.326,30.173,-5.000],[0.00000000,0.86797931,-0.49660035,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[178.965,28.541,-5.000],[0.00000000,0.86981954,-0.49337002,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.627,26.948,-5.000],[0.00000000,0.87164774,-0.49013286,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[181.931,26.767,-5.000],[0.00000000,0.87164774,-0.49013286,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[184.290,25.356,-5.000],[0.00000000,0.87391530,-0.48607824,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.676,23.989,-5.000],[0.00000000,0.87616399,-0.48201313,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[187.191,23.693,-5.000],[0.00000000,0.87645438,-0.48148491,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[189.061,22.622,-3.653],[0.00000000,0.87750440,-0.47956858,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.461,21.281,-1.935],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,0.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,5.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,6.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,15.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_563()
    MoveL [[151.572,39.069,6.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.572,39.069,5.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.572,39.069,0.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.016,37.465,-1.827],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.459,35.862,-3.653],[0.00000000,0.86182444,-0.50720669,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.266,34.688,-5.000],[0.00000000,0.86224093,-0.50649836,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[158.910,34.270,-5.000],[0.00000000,0.86238913,-0.50624597,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.259,33.394,-5.000],[0.00000000,0.86238913,-0.50624597,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[163.478,31.302,-5.000],[0.00000000,0.86366895,-0.50405946,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.718,29.244,-5.000],[0.00000000,0.86494323,-0.50186972,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[167.009,29.059,-5.000],[0.00000000,0.86494323,-0.50186972,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[169.958,27.185,-5.000],[0.00000000,0.86646575,-0.49923652,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.930,25.347,-5.000],[0.00000000,0.86798026,-0.49659870,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[173.222,25.167,-5.000],[0.00000000,0.86798026,-0.49659870,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[175.902,23.509,-5.000],[0.00000000,0.86982089,-0.49336763,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.606,21.892,-5.000],[0.00000000,0.87164950,-0.49012973,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[178.898,21.717,-5.000],[0.00000000,0.87164950,-0.49012973,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[181.311,20.274,-5.000],[0.00000000,0.87391793,-0.48607350,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.750,18.876,-5.000],[0.00000000,0.87616749,-0.48200677,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[184.319,18.550,-5.000],[0.00000000,0.87648060,-0.48143719,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[186.189,17.478,-3.653],[0.00000000,0.87750614,-0.47956539,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.643,16.108,-1.896],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,0.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,5.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,6.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,15.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_564()
    MoveL [[249.900,16.210,6.000],[0.00000000,0.55229641,-0.83364781,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.210,5.000],[0.00000000,0.55229641,-0.83364781,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.210,0.000],[0.00000000,0.55229641,-0.83364781,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.653,19.118,-1.824],[0.00000000,0.55229641,-0.83364781,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.405,22.025,-3.647],[0.00000000,0.55499428,-0.83185416,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.194,24.179,-5.000],[0.00000000,0.55699179,-0.83051800,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[249.120,24.929,-5.000],[0.00000000,0.55768632,-0.83005178,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[249.025,25.892,-5.000],[0.00000000,0.55768632,-0.83005178,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[248.646,29.759,-5.000],[0.00000000,0.55621240,-0.83104017,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.293,33.629,-5.000],[0.00000000,0.55473672,-0.83202595,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[248.259,34.005,-5.000],[0.00000000,0.55473672,-0.83202595,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[247.873,38.251,-5.000],[0.00000000,0.55349830,-0.83285031,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.511,42.499,-5.000],[0.00000000,0.55225865,-0.83367283,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[247.479,42.875,-5.000],[0.00000000,0.55225865,-0.83367283,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[247.086,47.499,-5.000],[0.00000000,0.55120357,-0.83437080,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.716,52.125,-5.000],[0.00000000,0.55014760,-0.83506743,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.519,54.590,-5.000],[0.00000000,0.55014760,-0.83506743,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.458,55.355,-5.000],[0.00000000,0.55002389,-0.83514892,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.286,57.503,-3.653],[0.00000000,0.54967649,-0.83537761,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.060,60.417,-1.827],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,0.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,5.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,6.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,15.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_565()
    MoveL [[244.140,15.611,6.000],[0.00000000,0.55938229,-0.82890980,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.140,15.611,5.000],[0.00000000,0.55938229,-0.82890980,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.140,15.611,0.000],[0.00000000,0.55938229,-0.82890980,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.842,18.518,-1.827],[0.00000000,0.55938229,-0.82890980,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.545,21.425,-3.653],[0.00000000,0.55853483,-0.82948107,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.334,23.570,-5.000],[0.00000000,0.55790957,-0.82990175,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.259,24.334,-5.000],[0.00000000,0.55768678,-0.83005147,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.163,25.315,-5.000],[0.00000000,0.55768678,-0.83005147,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[242.781,29.205,-5.000],[0.00000000,0.55621276,-0.83103993,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.427,33.098,-5.000],[0.00000000,0.55473698,-0.83202577,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[242.393,33.470,-5.000],[0.00000000,0.55473698,-0.83202577,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[242.005,37.735,-5.000],[0.00000000,0.55349851,-0.83285017,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.642,42.002,-5.000],[0.00000000,0.55225881,-0.83367272,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[241.610,42.375,-5.000],[0.00000000,0.55225881,-0.83367272,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[241.215,47.015,-5.000],[0.00000000,0.55120370,-0.83437071,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.844,51.657,-5.000],[0.00000000,0.55014770,-0.83506737,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.646,54.134,-5.000],[0.00000000,0.55014770,-0.83506737,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[240.585,54.899,-5.000],[0.00000000,0.55002397,-0.83514887,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[240.414,57.047,-3.653],[0.00000000,0.54967654,-0.83537758,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.187,59.961,-1.827],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,0.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,5.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,6.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,15.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_566()
    MoveL [[245.500,57.706,6.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.500,57.706,5.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.500,57.706,0.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.474,59.811,-1.827],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.447,61.917,-3.653],[0.00000000,0.80252338,-0.59662067,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.918,63.435,-5.000],[0.00000000,0.80504813,-0.59320950,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[239.373,63.976,-5.000],[0.00000000,0.80594392,-0.59199189,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[239.223,64.125,-5.000],[0.00000000,0.80594392,-0.59199189,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[236.998,66.333,-5.000],[0.00000000,0.81178242,-0.58396002,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.688,68.450,-5.000],[0.00000000,0.81754087,-0.57587058,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[234.465,68.654,-5.000],[0.00000000,0.81754087,-0.57587058,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[231.931,70.976,-5.000],[0.00000000,0.82225360,-0.56912127,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.322,73.214,-5.000],[0.00000000,0.82691061,-0.56233339,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[229.087,73.415,-5.000],[0.00000000,0.82691061,-0.56233339,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[226.244,75.854,-5.000],[0.00000000,0.83078281,-0.55659673,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.334,78.214,-5.000],[0.00000000,0.83461522,-0.55083340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[223.089,78.412,-5.000],[0.00000000,0.83461522,-0.55083340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[219.934,80.970,-5.000],[0.00000000,0.83784629,-0.54590622,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.720,83.452,-5.000],[0.00000000,0.84104827,-0.54096008,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[215.314,84.538,-5.000],[0.00000000,0.84104827,-0.54096008,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.706,85.008,-5.000],[0.00000000,0.84142146,-0.54037943,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.001,86.325,-3.653],[0.00000000,0.84246704,-0.53874788,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.669,88.087,-1.827],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,0.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,5.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,6.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,15.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_567()
    MoveL [[241.256,53.621,6.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.256,53.621,5.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.256,53.621,0.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.229,55.727,-1.827],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.203,57.833,-3.653],[0.00000000,0.80253036,-0.59661128,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.673,59.351,-5.000],[0.00000000,0.80506019,-0.59319313,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[235.128,59.891,-5.000],[0.00000000,0.80595778,-0.59197302,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[235.070,59.949,-5.000],[0.00000000,0.80595778,-0.59197302,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[232.937,62.066,-5.000],[0.00000000,0.81179312,-0.58394514,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.722,64.096,-5.000],[0.00000000,0.81754850,-0.57585974,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[230.482,64.316,-5.000],[0.00000000,0.81754850,-0.57585974,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[228.026,66.566,-5.000],[0.00000000,0.82225960,-0.56911260,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.498,68.734,-5.000],[0.00000000,0.82691501,-0.56232693,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[225.250,68.947,-5.000],[0.00000000,0.82691501,-0.56232693,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[222.474,71.328,-5.000],[0.00000000,0.83078632,-0.55659150,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.633,73.631,-5.000],[0.00000000,0.83461785,-0.55082941,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[219.377,73.838,-5.000],[0.00000000,0.83461785,-0.55082941,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[216.281,76.349,-5.000],[0.00000000,0.83784842,-0.54590295,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.126,78.785,-5.000],[0.00000000,0.84104990,-0.54095754,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[211.762,79.839,-5.000],[0.00000000,0.84104990,-0.54095754,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.155,80.308,-5.000],[0.00000000,0.84142288,-0.54037722,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[209.449,81.625,-3.653],[0.00000000,0.84246786,-0.53874661,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.118,83.387,-1.827],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,0.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,5.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,6.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,15.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_568()
    MoveL [[193.944,89.566,6.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.944,89.566,5.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.944,89.566,0.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.183,86.319,-3.338],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[198.584,86.012,-3.653],[0.00000000,0.84411556,-0.53616129,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[198.989,85.711,-3.969],[0.00000000,0.84609167,-0.53303742,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[199.395,85.410,-4.284],[0.00000000,0.84983699,-0.52704563,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[199.809,85.120,-4.600],[0.00000000,0.85353987,-0.52102753,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[199.818,85.113,-4.608],[0.00000000,0.85353987,-0.52102753,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[200.242,84.817,-4.931],[0.00000000,0.85860559,-0.51263675,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[200.335,84.757,-5.000],[0.00000000,0.85968070,-0.51083176,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[200.677,84.537,-5.000],[0.00000000,0.86358883,-0.50419672,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[201.144,84.237,-5.000],[0.00000000,0.86358883,-0.50419672,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[202.046,83.657,-5.000],[0.00000000,0.86945861,-0.49400579,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[202.974,83.120,-5.000],[0.00000000,0.87520815,-0.48374653,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[203.020,83.093,-5.000],[0.00000000,0.87520815,-0.48374653,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[203.995,82.529,-5.000],[0.00000000,0.88020820,-0.47458775,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[204.992,82.007,-5.000],[0.00000000,0.88511240,-0.46537730,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[205.043,81.980,-5.000],[0.00000000,0.88511240,-0.46537730,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[206.091,81.431,-5.000],[0.00000000,0.88939768,-0.45713430,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[207.159,80.921,-5.000],[0.00000000,0.89360619,-0.44885185,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[207.213,80.896,-5.000],[0.00000000,0.89360619,-0.44885185,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[208.335,80.360,-5.000],[0.00000000,0.89730199,-0.44141720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[209.473,79.862,-5.000],[0.00000000,0.90093593,-0.43395212,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[209.530,79.837,-5.000],[0.00000000,0.90093593,-0.43395212,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[210.726,79.314,-5.000],[0.00000000,0.90414331,-0.42722930,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[211.937,78.827,-5.000],[0.00000000,0.90730052,-0.42048278,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[211.997,78.803,-5.000],[0.00000000,0.90730052,-0.42048278,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[213.267,78.292,-5.000],[0.00000000,0.91010102,-0.41438646,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[214.551,77.815,-5.000],[0.00000000,0.91286055,-0.40827150,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[214.613,77.792,-5.000],[0.00000000,0.91286055,-0.40827150,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[215.958,77.292,-5.000],[0.00000000,0.91644959,-0.40015016,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[217.321,76.840,-5.000],[0.00000000,0.91996638,-0.39199726,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[218.876,76.325,-5.000],[0.00000000,0.91996638,-0.39199726,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[221.793,75.358,-5.000],[0.00000000,0.92385655,-0.38273891,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.747,74.509,-5.000],[0.00000000,0.92765354,-0.37344196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[225.427,74.313,-5.000],[0.00000000,0.92765354,-0.37344196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[226.165,74.101,-5.000],[0.00000000,0.92808328,-0.37237270,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[228.236,73.505,-3.653],[0.00000000,0.92928315,-0.36936814,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.058,72.747,-1.827],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,0.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,5.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,6.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,15.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_569()
    MoveL [[197.526,94.243,6.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.526,94.243,5.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.526,94.243,0.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.833,90.943,-3.391],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[202.166,90.688,-3.653],[0.00000000,0.84412127,-0.53615230,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[202.503,90.438,-3.915],[0.00000000,0.84610302,-0.53301939,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[202.839,90.188,-4.177],[0.00000000,0.84984737,-0.52702889,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[203.182,89.948,-4.439],[0.00000000,0.85354931,-0.52101208,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[203.197,89.938,-4.450],[0.00000000,0.85354931,-0.52101208,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[203.554,89.688,-4.723],[0.00000000,0.85862476,-0.51260464,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[203.921,89.452,-4.995],[0.00000000,0.86361741,-0.50414777,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[203.928,89.448,-5.000],[0.00000000,0.86361741,-0.50414777,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[204.332,89.188,-5.000],[0.00000000,0.86361741,-0.50414777,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[205.110,88.688,-5.000],[0.00000000,0.86948270,-0.49396340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[205.911,88.225,-5.000],[0.00000000,0.87522789,-0.48371080,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[205.972,88.189,-5.000],[0.00000000,0.87522789,-0.48371080,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[206.834,87.691,-5.000],[0.00000000,0.88022488,-0.47455680,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.716,87.229,-5.000],[0.00000000,0.88512613,-0.46535120,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[207.779,87.196,-5.000],[0.00000000,0.88512613,-0.46535120,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[208.725,86.700,-5.000],[0.00000000,0.88940932,-0.45711166,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[209.688,86.240,-5.000],[0.00000000,0.89361581,-0.44883270,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[209.753,86.209,-5.000],[0.00000000,0.89361581,-0.44883270,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[210.782,85.718,-5.000],[0.00000000,0.89731018,-0.44140055,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[211.826,85.262,-5.000],[0.00000000,0.90094274,-0.43393799,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[211.893,85.232,-5.000],[0.00000000,0.90094274,-0.43393799,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[213.004,84.747,-5.000],[0.00000000,0.90414914,-0.42721697,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[214.129,84.294,-5.000],[0.00000000,0.90730539,-0.42047226,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[214.197,84.266,-5.000],[0.00000000,0.90730539,-0.42047226,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[215.390,83.786,-5.000],[0.00000000,0.91010520,-0.41437726,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[216.596,83.339,-5.000],[0.00000000,0.91286407,-0.40826362,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[216.666,83.313,-5.000],[0.00000000,0.91286407,-0.40826362,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[217.941,82.839,-5.000],[0.00000000,0.91645585,-0.40013581,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[219.232,82.411,-5.000],[0.00000000,0.91997527,-0.39197641,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[220.735,81.913,-5.000],[0.00000000,0.91997527,-0.39197641,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[223.529,80.987,-5.000],[0.00000000,0.92386343,-0.38272230,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.358,80.174,-5.000],[0.00000000,0.92765851,-0.37342963,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[226.955,80.002,-5.000],[0.00000000,0.92765851,-0.37342963,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[227.693,79.790,-5.000],[0.00000000,0.92808758,-0.37236199,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[229.764,79.195,-3.653],[0.00000000,0.92928561,-0.36936196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.587,78.436,-1.827],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,0.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,5.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,6.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,15.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_570()
    MoveL [[236.672,114.797,6.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.672,114.797,5.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.672,114.797,0.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.773,114.425,-1.827],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.874,114.054,-3.653],[0.00000000,0.98439418,-0.17597756,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.739,113.762,-5.000],[0.00000000,0.98466589,-0.17445080,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[227.979,113.658,-5.000],[0.00000000,0.98476210,-0.17390688,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[227.416,113.581,-5.000],[0.00000000,0.98476210,-0.17390688,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[224.531,113.186,-5.000],[0.00000000,0.98558848,-0.16916072,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.654,112.736,-5.000],[0.00000000,0.98639198,-0.16441063,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[221.368,112.691,-5.000],[0.00000000,0.98639198,-0.16441063,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[218.777,112.286,-5.000],[0.00000000,0.98733601,-0.15864301,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.197,111.821,-5.000],[0.00000000,0.98824631,-0.15286996,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[215.911,111.769,-5.000],[0.00000000,0.98824631,-0.15286996,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[213.617,111.355,-5.000],[0.00000000,0.98932562,-0.14572174,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.335,110.875,-5.000],[0.00000000,0.99035321,-0.13856591,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[211.050,110.815,-5.000],[0.00000000,0.99035321,-0.13856591,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[209.054,110.395,-5.000],[0.00000000,0.99158012,-0.12949468,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.076,109.902,-5.000],[0.00000000,0.99272393,-0.12041259,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[205.979,109.629,-5.000],[0.00000000,0.99272393,-0.12041259,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[205.097,109.409,-5.000],[0.00000000,0.99372664,-0.11183637,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[204.223,109.159,-5.000],[0.00000000,0.99465525,-0.10325181,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[204.151,109.139,-5.000],[0.00000000,0.99465525,-0.10325181,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[203.814,109.042,-5.000],[0.00000000,0.99494881,-0.10038356,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[203.348,108.909,-4.697],[0.00000000,0.99534127,-0.09641448,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[202.552,108.657,-4.175],[0.00000000,0.99598030,-0.08957259,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[201.756,108.406,-3.653],[0.00000000,0.99631852,-0.08572863,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[200.963,108.142,-3.131],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,0.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,5.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,6.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,15.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_571()
    MoveL [[235.923,120.640,6.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.923,120.640,5.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.923,120.640,0.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.024,120.268,-1.827],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.126,119.896,-3.653],[0.00000000,0.98439445,-0.17597602,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.990,119.604,-5.000],[0.00000000,0.98466636,-0.17444813,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[227.230,119.500,-5.000],[0.00000000,0.98476264,-0.17390381,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[226.626,119.418,-5.000],[0.00000000,0.98476264,-0.17390381,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[223.679,119.015,-5.000],[0.00000000,0.98558920,-0.16915651,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.741,118.555,-5.000],[0.00000000,0.98639287,-0.16440529,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[220.468,118.513,-5.000],[0.00000000,0.98639287,-0.16440529,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[217.802,118.096,-5.000],[0.00000000,0.98733722,-0.15863546,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.147,117.616,-5.000],[0.00000000,0.98824782,-0.15286021,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[214.880,117.568,-5.000],[0.00000000,0.98824782,-0.15286021,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[212.491,117.137,-5.000],[0.00000000,0.98932773,-0.14570737,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.117,116.637,-5.000],[0.00000000,0.99035587,-0.13854691,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[209.857,116.583,-5.000],[0.00000000,0.99035587,-0.13854691,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[207.742,116.137,-5.000],[0.00000000,0.99158396,-0.12946527,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.644,115.615,-5.000],[0.00000000,0.99272877,-0.12037275,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[204.502,115.330,-5.000],[0.00000000,0.99272877,-0.12037275,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[203.547,115.092,-5.000],[0.00000000,0.99372991,-0.11180730,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[202.600,114.821,-5.000],[0.00000000,0.99465715,-0.10323354,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[202.540,114.804,-5.000],[0.00000000,0.99465715,-0.10323354,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[201.951,114.636,-5.000],[0.00000000,0.99511815,-0.09869076,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[201.653,114.550,-4.806],[0.00000000,0.99534353,-0.09639115,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[200.774,114.272,-4.230],[0.00000000,0.99598285,-0.08954421,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[199.894,113.994,-3.653],[0.00000000,0.99631975,-0.08571444,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[199.019,113.703,-3.077],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,0.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,5.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,6.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,15.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_572()
    MoveL [[187.980,165.838,6.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.980,165.838,5.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.980,165.838,0.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.582,164.508,-1.827],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.184,163.177,-3.653],[0.00000000,0.89038267,-0.45521281,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.128,162.246,-5.000],[0.00000000,0.89252387,-0.45100017,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[195.820,161.914,-5.000],[0.00000000,0.89328173,-0.44949722,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[196.624,161.529,-5.000],[0.00000000,0.89328173,-0.44949722,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[200.064,159.881,-5.000],[0.00000000,0.89857850,-0.43881282,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.578,158.398,-5.000],[0.00000000,0.90374747,-0.42806601,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[203.743,158.328,-5.000],[0.00000000,0.90374747,-0.42806601,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[207.423,156.776,-5.000],[0.00000000,0.90832708,-0.41826057,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.167,155.384,-5.000],[0.00000000,0.91280031,-0.40840615,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[211.343,155.318,-5.000],[0.00000000,0.91280031,-0.40840615,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[215.263,153.861,-5.000],[0.00000000,0.91677079,-0.39941373,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.237,152.559,-5.000],[0.00000000,0.92065267,-0.39038270,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[220.807,152.045,-5.000],[0.00000000,0.92065267,-0.39038270,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.537,151.806,-5.000],[0.00000000,0.92112129,-0.38927571,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[223.584,151.135,-3.653],[0.00000000,0.92242979,-0.38616483,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.378,150.276,-1.827],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,0.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,5.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,6.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,15.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_573()
    MoveL [[190.661,171.083,6.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.661,171.083,5.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.661,171.083,0.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.263,169.753,-1.827],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.866,168.423,-3.653],[0.00000000,0.89038540,-0.45520746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.809,167.491,-5.000],[0.00000000,0.89252857,-0.45099086,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[198.501,167.160,-5.000],[0.00000000,0.89328713,-0.44948650,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[199.172,166.838,-5.000],[0.00000000,0.89328713,-0.44948650,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[202.479,165.253,-5.000],[0.00000000,0.89858319,-0.43880320,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.857,163.828,-5.000],[0.00000000,0.90375149,-0.42805752,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[206.035,163.753,-5.000],[0.00000000,0.90375149,-0.42805752,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[209.592,162.253,-5.000],[0.00000000,0.90833058,-0.41825299,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.210,160.908,-5.000],[0.00000000,0.91280330,-0.40839948,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[213.398,160.838,-5.000],[0.00000000,0.91280330,-0.40839948,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[217.204,159.423,-5.000],[0.00000000,0.91677338,-0.39940778,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.063,158.158,-5.000],[0.00000000,0.92065489,-0.39037748,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[222.538,157.675,-5.000],[0.00000000,0.92065489,-0.39037748,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[223.268,157.436,-5.000],[0.00000000,0.92112320,-0.38927117,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[225.316,156.765,-3.653],[0.00000000,0.92243089,-0.38616222,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.109,155.906,-1.827],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,0.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,5.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,6.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,15.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_574()
    MoveL [[225.905,163.548,6.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.905,163.548,5.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.905,163.548,0.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.994,163.804,-1.827],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.083,164.059,-3.653],[0.00000000,0.95848845,-0.28513136,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.938,164.270,-5.000],[0.00000000,0.95793410,-0.28698826,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[217.174,164.345,-5.000],[0.00000000,0.95773578,-0.28764941,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.970,164.464,-5.000],[0.00000000,0.95773578,-0.28764941,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[212.526,164.802,-5.000],[0.00000000,0.95599253,-0.29339100,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.090,165.224,-5.000],[0.00000000,0.95421487,-0.29912202,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[208.758,165.265,-5.000],[0.00000000,0.95421487,-0.29912202,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.654,165.645,-5.000],[0.00000000,0.95202439,-0.30602214,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.563,166.116,-5.000],[0.00000000,0.94978402,-0.31290623,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[202.233,166.166,-5.000],[0.00000000,0.94978402,-0.31290623,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[199.473,166.586,-5.000],[0.00000000,0.94696503,-0.32133663,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.729,167.104,-5.000],[0.00000000,0.94407121,-0.32974165,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[196.400,167.166,-5.000],[0.00000000,0.94407121,-0.32974165,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[193.986,167.622,-5.000],[0.00000000,0.94033867,-0.34023991,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.593,168.185,-5.000],[0.00000000,0.93648938,-0.35069593,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.299,168.254,-5.000],[0.00000000,0.93619973,-0.35146844,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[189.201,168.748,-3.653],[0.00000000,0.93411823,-0.35696378,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.825,169.375,-2.117],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,0.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,5.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,6.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,15.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_575()
    MoveL [[225.390,157.680,6.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.390,157.680,5.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.390,157.680,0.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.479,157.935,-1.827],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.567,158.191,-3.653],[0.00000000,0.95848788,-0.28513327,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.423,158.402,-5.000],[0.00000000,0.95793310,-0.28699159,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[216.659,158.477,-5.000],[0.00000000,0.95773462,-0.28765324,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.404,158.601,-5.000],[0.00000000,0.95773462,-0.28765324,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[211.882,158.947,-5.000],[0.00000000,0.95599094,-0.29339617,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.369,159.378,-5.000],[0.00000000,0.95421283,-0.29912853,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[208.053,159.417,-5.000],[0.00000000,0.95421283,-0.29912853,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[204.857,159.809,-5.000],[0.00000000,0.95202149,-0.30603119,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.672,160.294,-5.000],[0.00000000,0.94978021,-0.31291780,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[201.364,160.341,-5.000],[0.00000000,0.94978021,-0.31291780,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[198.488,160.778,-5.000],[0.00000000,0.94695938,-0.32135327,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.630,161.318,-5.000],[0.00000000,0.94406364,-0.32976332,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[195.332,161.374,-5.000],[0.00000000,0.94406364,-0.32976332,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[192.772,161.858,-5.000],[0.00000000,0.94032692,-0.34027236,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.235,162.455,-5.000],[0.00000000,0.93647323,-0.35073906,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[189.796,162.558,-5.000],[0.00000000,0.93606729,-0.35182101,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[187.699,163.052,-3.653],[0.00000000,0.93411001,-0.35698529,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.179,163.717,-2.024],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,0.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,5.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,6.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,15.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_576()
    MoveL [[157.737,189.883,6.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.737,189.883,5.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.737,189.883,0.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.993,192.774,-2.491],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.713,194.123,-3.653],[0.00000000,0.79360877,-0.60842840,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.464,195.500,-4.815],[0.00000000,0.79022977,-0.61281067,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[152.265,195.718,-5.000],[0.00000000,0.78918685,-0.61415318,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[151.214,196.876,-5.000],[0.00000000,0.78362761,-0.62123085,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[150.024,198.305,-5.000],[0.00000000,0.77693573,-0.62957991,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[149.999,198.336,-5.000],[0.00000000,0.77693573,-0.62957991,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[148.784,199.795,-5.000],[0.00000000,0.77047299,-0.63747264,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[147.630,201.303,-5.000],[0.00000000,0.76393008,-0.64529903,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[147.604,201.336,-5.000],[0.00000000,0.76393008,-0.64529903,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[146.424,202.878,-5.000],[0.00000000,0.75763173,-0.65268229,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[145.304,204.464,-5.000],[0.00000000,0.75126202,-0.66000408,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[145.278,204.501,-5.000],[0.00000000,0.75126202,-0.66000408,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[144.132,206.124,-5.000],[0.00000000,0.74514719,-0.66690004,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[143.047,207.789,-5.000],[0.00000000,0.73896907,-0.67373935,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[143.020,207.829,-5.000],[0.00000000,0.73896907,-0.67373935,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[141.909,209.534,-5.000],[0.00000000,0.73305164,-0.68017298,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.858,211.277,-5.000],[0.00000000,0.72707821,-0.68655465,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[140.831,211.321,-5.000],[0.00000000,0.72707821,-0.68655465,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[139.754,213.107,-5.000],[0.00000000,0.72136741,-0.69255257,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.736,214.928,-5.000],[0.00000000,0.71560714,-0.69850299,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[138.710,214.975,-5.000],[0.00000000,0.71560714,-0.69850299,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[137.666,216.843,-5.000],[0.00000000,0.71010827,-0.70409250,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.681,218.743,-5.000],[0.00000000,0.70456573,-0.70963873,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[136.655,218.792,-5.000],[0.00000000,0.70456573,-0.70963873,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[135.644,220.741,-5.000],[0.00000000,0.69928077,-0.71484712,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.692,222.720,-5.000],[0.00000000,0.69395730,-0.72001616,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[134.667,222.772,-5.000],[0.00000000,0.69395730,-0.72001616,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[133.690,224.802,-5.000],[0.00000000,0.68888555,-0.72487013,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.770,226.859,-5.000],[0.00000000,0.68377984,-0.72968838,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[132.745,226.914,-5.000],[0.00000000,0.68377984,-0.72968838,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[131.801,229.026,-5.000],[0.00000000,0.67657771,-0.73637124,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.940,231.173,-5.000],[0.00000000,0.66931027,-0.74298301,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.010,233.493,-5.000],[0.00000000,0.66931027,-0.74298301,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.219,237.961,-5.000],[0.00000000,0.66042121,-0.75089535,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.704,242.333,-5.000],[0.00000000,0.65178583,-0.75840308,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[126.643,242.508,-4.884],[0.00000000,0.65143863,-0.75870133,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[125.303,246.374,-2.327],[0.00000000,0.65143863,-0.75870133,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[124.897,247.547,-1.552],[0.00000000,0.64962094,-0.76025827,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[124.501,248.723,-0.776],[0.00000000,0.64779954,-0.76181084,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,0.000],[0.00000000,0.64779954,-0.76181084,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,5.000],[0.00000000,0.64779954,-0.76181084,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,6.000],[0.00000000,0.64779954,-0.76181084,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,15.000],[0.00000000,0.64779954,-0.76181084,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_577()
    MoveL [[162.010,193.937,6.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.010,193.937,5.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.010,193.937,0.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[159.178,196.922,-2.572],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.987,198.177,-3.653],[0.00000000,0.79360607,-0.60843193,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.823,199.459,-4.735],[0.00000000,0.79022431,-0.61281770,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[156.538,199.773,-5.000],[0.00000000,0.78861352,-0.61488920,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[155.660,200.740,-5.000],[0.00000000,0.78362224,-0.62123762,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[154.553,202.070,-5.000],[0.00000000,0.77693046,-0.62958642,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[154.524,202.105,-5.000],[0.00000000,0.77693046,-0.62958642,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[153.388,203.470,-5.000],[0.00000000,0.77046786,-0.63747885,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[152.309,204.880,-5.000],[0.00000000,0.76392508,-0.64530494,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[152.279,204.918,-5.000],[0.00000000,0.76392508,-0.64530494,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[151.170,206.366,-5.000],[0.00000000,0.75762690,-0.65268789,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[150.118,207.857,-5.000],[0.00000000,0.75125736,-0.66000937,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[150.089,207.899,-5.000],[0.00000000,0.75125736,-0.66000937,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[149.007,209.431,-5.000],[0.00000000,0.74514273,-0.66690503,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[147.983,211.002,-5.000],[0.00000000,0.73896480,-0.67374404,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[147.953,211.047,-5.000],[0.00000000,0.73896480,-0.67374404,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[146.900,212.664,-5.000],[0.00000000,0.73304756,-0.68017738,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[145.903,214.316,-5.000],[0.00000000,0.72707432,-0.68655876,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[145.874,214.364,-5.000],[0.00000000,0.72707432,-0.68655876,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[144.848,216.065,-5.000],[0.00000000,0.72136372,-0.69255641,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[143.879,217.799,-5.000],[0.00000000,0.71560364,-0.69850657,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[143.850,217.850,-5.000],[0.00000000,0.71560364,-0.69850657,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[142.853,219.635,-5.000],[0.00000000,0.71010496,-0.70409584,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.911,221.450,-5.000],[0.00000000,0.70456261,-0.70964183,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[141.883,221.504,-5.000],[0.00000000,0.70456261,-0.70964183,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[140.914,223.374,-5.000],[0.00000000,0.69927782,-0.71485001,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.001,225.271,-5.000],[0.00000000,0.69395453,-0.72001883,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[139.974,225.328,-5.000],[0.00000000,0.69395453,-0.72001883,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[139.033,227.281,-5.000],[0.00000000,0.68888294,-0.72487261,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.148,229.261,-5.000],[0.00000000,0.68377740,-0.72969067,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[138.122,229.320,-5.000],[0.00000000,0.68377740,-0.72969067,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[137.210,231.358,-5.000],[0.00000000,0.67657249,-0.73637604,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.379,233.431,-5.000],[0.00000000,0.66930221,-0.74299027,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.474,235.688,-5.000],[0.00000000,0.66930221,-0.74299027,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.739,240.018,-5.000],[0.00000000,0.66041409,-0.75090161,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.932,242.347,-5.000],[0.00000000,0.65567969,-0.75503916,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.211,244.426,-3.625],[0.00000000,0.65143246,-0.75870663,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.599,249.077,-0.548],[0.00000000,0.65143246,-0.75870663,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[130.503,249.353,-0.366],[0.00000000,0.65720508,-0.75371180,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[130.399,249.627,-0.183],[0.00000000,0.66293941,-0.74867305,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,0.000],[0.00000000,0.66293941,-0.74867305,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,5.000],[0.00000000,0.66293941,-0.74867305,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,6.000],[0.00000000,0.66293941,-0.74867305,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,15.000],[0.00000000,0.66293941,-0.74867305,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_578()
    MoveL [[142.821,172.817,6.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.821,172.817,5.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.821,172.817,0.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.937,168.276,-2.922],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.730,165.048,-5.000],[0.00000000,0.56108486,-0.82775828,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[144.911,164.311,-5.000],[0.00000000,0.56196651,-0.82715998,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[145.976,160.368,-5.000],[0.00000000,0.56669925,-0.82392473,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.539,158.284,-5.000],[0.00000000,0.56669925,-0.82392473,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[147.042,156.426,-5.000],[0.00000000,0.57440949,-0.81856810,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[147.613,154.587,-5.000],[0.00000000,0.58206911,-0.81313932,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[147.636,154.514,-5.000],[0.00000000,0.58206911,-0.81313932,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[148.185,152.749,-5.000],[0.00000000,0.58760297,-0.80914940,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[148.782,150.999,-5.000],[0.00000000,0.59310947,-0.80512183,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[148.806,150.928,-5.000],[0.00000000,0.59310947,-0.80512183,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[149.378,149.250,-5.000],[0.00000000,0.59898952,-0.80075686,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[150.000,147.589,-5.000],[0.00000000,0.60483745,-0.79634896,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[150.026,147.519,-5.000],[0.00000000,0.60483745,-0.79634896,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[150.621,145.929,-5.000],[0.00000000,0.61108370,-0.79156599,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[151.266,144.358,-5.000],[0.00000000,0.61729212,-0.78673403,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[151.293,144.290,-5.000],[0.00000000,0.61729212,-0.78673403,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[151.910,142.787,-5.000],[0.00000000,0.62392322,-0.78148565,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[152.578,141.306,-5.000],[0.00000000,0.63050970,-0.77618137,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[152.607,141.240,-5.000],[0.00000000,0.63050970,-0.77618137,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[153.245,139.825,-5.000],[0.00000000,0.63754180,-0.77041576,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[153.934,138.433,-5.000],[0.00000000,0.64452119,-0.76458645,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[153.965,138.370,-5.000],[0.00000000,0.64452119,-0.76458645,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[154.623,137.041,-5.000],[0.00000000,0.65196651,-0.75824776,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[155.332,135.739,-5.000],[0.00000000,0.65934950,-0.75183658,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[155.365,135.680,-5.000],[0.00000000,0.65934950,-0.75183658,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[156.041,134.438,-5.000],[0.00000000,0.66721445,-0.74486568,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[156.770,133.225,-5.000],[0.00000000,0.67500570,-0.73781251,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[156.804,133.169,-5.000],[0.00000000,0.67500570,-0.73781251,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[157.498,132.013,-5.000],[0.00000000,0.68328861,-0.73014839,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[158.244,130.889,-5.000],[0.00000000,0.69148451,-0.72239128,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[158.278,130.836,-5.000],[0.00000000,0.69148451,-0.72239128,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[158.989,129.765,-5.000],[0.00000000,0.70017306,-0.71397317,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[159.751,128.730,-5.000],[0.00000000,0.70875913,-0.70545057,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[160.513,127.694,-5.000],[0.00000000,0.71324463,-0.70091519,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.979,127.095,-5.000],[0.00000000,0.71587908,-0.69822428,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[161.301,126.679,-4.671],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,0.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,6.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,15.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_579()
    MoveL [[135.249,173.591,6.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.249,173.591,5.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.249,173.591,0.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[136.935,166.731,-4.415],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[137.158,165.822,-5.000],[0.00000000,0.55826364,-0.82966361,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[137.950,162.600,-5.000],[0.00000000,0.56197350,-0.82715523,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.060,158.493,-5.000],[0.00000000,0.56671317,-0.82391515,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.643,156.336,-5.000],[0.00000000,0.56671317,-0.82391515,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.170,154.386,-5.000],[0.00000000,0.57441872,-0.81856162,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.769,152.458,-5.000],[0.00000000,0.58207370,-0.81313603,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[140.790,152.391,-5.000],[0.00000000,0.58207370,-0.81313603,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[141.369,150.529,-5.000],[0.00000000,0.58760803,-0.80914573,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[141.998,148.684,-5.000],[0.00000000,0.59311500,-0.80511776,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[142.020,148.619,-5.000],[0.00000000,0.59311500,-0.80511776,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[142.628,146.838,-5.000],[0.00000000,0.59899561,-0.80075231,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[143.287,145.076,-5.000],[0.00000000,0.60484410,-0.79634391,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[143.311,145.013,-5.000],[0.00000000,0.60484410,-0.79634391,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[143.947,143.314,-5.000],[0.00000000,0.61109102,-0.79156034,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[144.636,141.634,-5.000],[0.00000000,0.61730011,-0.78672776,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[144.660,141.575,-5.000],[0.00000000,0.61730011,-0.78672776,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[145.325,139.955,-5.000],[0.00000000,0.62393200,-0.78147863,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[146.044,138.359,-5.000],[0.00000000,0.63051926,-0.77617360,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[146.070,138.302,-5.000],[0.00000000,0.63051926,-0.77617360,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[146.763,136.764,-5.000],[0.00000000,0.63755229,-0.77040708,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[147.512,135.251,-5.000],[0.00000000,0.64453259,-0.76457684,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[147.539,135.197,-5.000],[0.00000000,0.64453259,-0.76457684,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[148.261,133.738,-5.000],[0.00000000,0.65197897,-0.75823705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[149.040,132.309,-5.000],[0.00000000,0.65936299,-0.75182475,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[149.068,132.258,-5.000],[0.00000000,0.65936299,-0.75182475,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[149.819,130.879,-5.000],[0.00000000,0.66722910,-0.74485255,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[150.628,129.533,-5.000],[0.00000000,0.67502150,-0.73779806,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[150.656,129.486,-5.000],[0.00000000,0.67502150,-0.73779806,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[151.436,128.186,-5.000],[0.00000000,0.68330566,-0.73013244,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[152.275,126.923,-5.000],[0.00000000,0.69150277,-0.72237381,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[152.303,126.881,-5.000],[0.00000000,0.69150277,-0.72237381,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[153.113,125.660,-5.000],[0.00000000,0.70019257,-0.71395404,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[153.982,124.480,-5.000],[0.00000000,0.70877986,-0.70542974,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[154.850,123.300,-5.000],[0.00000000,0.71325492,-0.70090471,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[155.748,122.143,-5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[156.884,120.678,-5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,0.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,6.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,15.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_580()
    MoveL [[128.899,169.395,6.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.899,169.395,5.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.899,169.395,0.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.944,165.142,-2.737],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.808,161.627,-5.000],[0.00000000,0.56115555,-0.82771037,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.989,160.889,-5.000],[0.00000000,0.56197996,-0.82715085,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.131,156.662,-5.000],[0.00000000,0.56672603,-0.82390631,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.746,154.388,-5.000],[0.00000000,0.56672603,-0.82390631,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.298,152.347,-5.000],[0.00000000,0.57442721,-0.81855567,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.925,150.328,-5.000],[0.00000000,0.58207788,-0.81313304,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[133.944,150.268,-5.000],[0.00000000,0.58207788,-0.81313304,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[134.553,148.309,-5.000],[0.00000000,0.58761261,-0.80914240,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.215,146.368,-5.000],[0.00000000,0.59311998,-0.80511409,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[135.235,146.310,-5.000],[0.00000000,0.59311998,-0.80511409,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[135.878,144.426,-5.000],[0.00000000,0.59900106,-0.80074823,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.575,142.562,-5.000],[0.00000000,0.60485002,-0.79633941,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[136.596,142.508,-5.000],[0.00000000,0.60485002,-0.79633941,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[137.273,140.698,-5.000],[0.00000000,0.61109749,-0.79155534,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[138.006,138.911,-5.000],[0.00000000,0.61730713,-0.78672225,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[138.027,138.859,-5.000],[0.00000000,0.61730713,-0.78672225,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[138.740,137.124,-5.000],[0.00000000,0.62393966,-0.78147252,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[139.511,135.413,-5.000],[0.00000000,0.63052754,-0.77616687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[139.533,135.365,-5.000],[0.00000000,0.63052754,-0.77616687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[140.282,133.702,-5.000],[0.00000000,0.63756129,-0.77039963,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[141.091,132.069,-5.000],[0.00000000,0.64454229,-0.76456866,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[141.113,132.024,-5.000],[0.00000000,0.64454229,-0.76456866,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[141.900,130.435,-5.000],[0.00000000,0.65198946,-0.75822802,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[142.748,128.878,-5.000],[0.00000000,0.65937426,-0.75181486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[142.770,128.837,-5.000],[0.00000000,0.65937426,-0.75181486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[143.596,127.320,-5.000],[0.00000000,0.66724122,-0.74484170,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[144.485,125.840,-5.000],[0.00000000,0.67503444,-0.73778622,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[144.508,125.803,-5.000],[0.00000000,0.67503444,-0.73778622,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[145.375,124.360,-5.000],[0.00000000,0.68331945,-0.73011953,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[146.306,122.957,-5.000],[0.00000000,0.69151740,-0.72235981,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[146.327,122.925,-5.000],[0.00000000,0.69151740,-0.72235981,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[147.237,121.555,-5.000],[0.00000000,0.70020800,-0.71393890,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[148.212,120.230,-5.000],[0.00000000,0.70879606,-0.70541346,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[149.187,118.906,-5.000],[0.00000000,0.71326297,-0.70089652,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[149.652,118.306,-5.000],[0.00000000,0.71531488,-0.69880228,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[150.195,117.606,-4.447],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,0.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,6.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,15.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_581()
    MoveL [[165.869,102.556,6.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.869,102.556,5.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.869,102.556,0.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[163.928,100.929,-1.583],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.987,99.302,-3.166],[0.00000000,0.23428864,-0.97216708,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.973,97.767,-4.749],[0.00000000,0.21478954,-0.97666036,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[159.653,97.523,-5.000],[0.00000000,0.21348704,-0.97694590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[158.343,96.526,-5.000],[0.00000000,0.20814435,-0.97809812,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[155.158,94.099,-5.000],[0.00000000,0.19623924,-0.98055605,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.984,91.657,-5.000],[0.00000000,0.18325614,-0.98306520,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[151.757,91.482,-5.000],[0.00000000,0.18223695,-0.98325464,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[148.811,89.215,-5.000],[0.00000000,0.17031687,-0.98538935,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.877,86.931,-5.000],[0.00000000,0.15720995,-0.98756520,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[145.653,86.757,-5.000],[0.00000000,0.15609468,-0.98774210,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[142.943,84.647,-5.000],[0.00000000,0.14417504,-0.98955220,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.248,82.520,-5.000],[0.00000000,0.13094075,-0.99139020,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[140.027,82.346,-5.000],[0.00000000,0.12971316,-0.99155156,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[137.552,80.393,-5.000],[0.00000000,0.11782525,-0.99303434,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.093,78.421,-5.000],[0.00000000,0.10447145,-0.99452789,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[134.877,78.247,-5.000],[0.00000000,0.10311310,-0.99466964,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[132.634,76.448,-5.000],[0.00000000,0.09131485,-0.99582207,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.409,74.626,-5.000],[0.00000000,0.07787088,-0.99696345,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[130.200,74.455,-5.000],[0.00000000,0.07636253,-0.99708012,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[128.183,72.805,-5.000],[0.00000000,0.06475898,-0.99790093,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.187,71.129,-5.000],[0.00000000,0.05129588,-0.99868350,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.192,69.454,-5.000],[0.00000000,0.05803198,-0.99831472,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[123.659,68.913,-5.000],[0.00000000,0.06492913,-0.99788988,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[122.363,67.597,-3.846],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.047,63.212,0.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.047,63.212,5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.047,63.212,6.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.047,63.212,15.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_582()
    MoveL [[169.666,100.329,6.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.666,100.329,5.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[169.666,100.329,0.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[167.158,98.227,-2.045],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.650,96.125,-4.091],[0.00000000,0.24649999,-0.96914279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[163.539,95.186,-5.000],[0.00000000,0.24222071,-0.97022118,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[162.150,94.013,-5.000],[0.00000000,0.23685329,-0.97154543,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[161.164,93.181,-5.000],[0.00000000,0.23266442,-0.97255708,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[158.126,90.614,-5.000],[0.00000000,0.22172975,-0.97510816,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.109,88.023,-5.000],[0.00000000,0.20970258,-0.97776522,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[154.887,87.832,-5.000],[0.00000000,0.20865926,-0.97798840,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[152.093,85.431,-5.000],[0.00000000,0.19785055,-0.98023220,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.322,83.003,-5.000],[0.00000000,0.18583200,-0.98258153,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[149.102,82.810,-5.000],[0.00000000,0.18467981,-0.98279874,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[146.551,80.575,-5.000],[0.00000000,0.17404586,-0.98473755,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.026,78.311,-5.000],[0.00000000,0.16206121,-0.98678071,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[143.809,78.116,-5.000],[0.00000000,0.16077651,-0.98699084,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[141.501,76.047,-5.000],[0.00000000,0.15039224,-0.98862641,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.222,73.946,-5.000],[0.00000000,0.13848546,-0.99036447,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[139.008,73.749,-5.000],[0.00000000,0.13703696,-0.99056594,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[136.943,71.845,-5.000],[0.00000000,0.12701755,-0.99190047,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.909,69.908,-5.000],[0.00000000,0.11526221,-0.99333510,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[134.699,69.708,-5.000],[0.00000000,0.11360744,-0.99352572,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[132.876,67.972,-5.000],[0.00000000,0.10413234,-0.99456345,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.088,66.198,-5.000],[0.00000000,0.09265044,-0.99569870,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.300,64.425,-5.000],[0.00000000,0.07871564,-0.99689711,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.534,62.630,-5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[126.972,62.060,-5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[121.360,56.359,0.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.360,56.359,5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.360,56.359,6.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.360,56.359,15.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_583()
    MoveL [[171.195,96.202,6.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.195,96.202,5.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.195,96.202,0.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.254,94.575,-1.583],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.313,92.948,-3.166],[0.00000000,0.25877024,-0.96593890,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.463,91.218,-4.749],[0.00000000,0.26377423,-0.96458445,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[165.170,90.943,-5.000],[0.00000000,0.26247740,-0.96493814,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[163.986,89.836,-5.000],[0.00000000,0.25723823,-0.96634802,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[161.093,87.130,-5.000],[0.00000000,0.24731125,-0.96893609,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.234,84.388,-5.000],[0.00000000,0.23628415,-0.97168400,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[158.019,84.182,-5.000],[0.00000000,0.23522393,-0.97194120,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[155.375,81.647,-5.000],[0.00000000,0.22558662,-0.97422311,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.767,79.075,-5.000],[0.00000000,0.21472514,-0.97667452,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[152.554,78.865,-5.000],[0.00000000,0.21354519,-0.97693319,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[150.160,76.503,-5.000],[0.00000000,0.20429494,-0.97890938,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.805,74.101,-5.000],[0.00000000,0.19366899,-0.98106693,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[147.594,73.886,-5.000],[0.00000000,0.19233886,-0.98132857,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[145.450,71.700,-5.000],[0.00000000,0.18362174,-0.98299698,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.351,69.471,-5.000],[0.00000000,0.17333966,-0.98486210,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[143.142,69.250,-5.000],[0.00000000,0.17181591,-0.98512907,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[141.251,67.243,-5.000],[0.00000000,0.16385644,-0.98648419,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.410,65.191,-5.000],[0.00000000,0.15408908,-0.98805696,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[139.204,64.961,-5.000],[0.00000000,0.15230640,-0.98833332,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[137.568,63.138,-5.000],[0.00000000,0.14546286,-0.98936371,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.988,61.267,-5.000],[0.00000000,0.13648832,-0.99064168,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[135.198,60.332,-5.000],[0.00000000,0.11865989,-0.99293496,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[134.408,59.396,-5.000],[0.00000000,0.10069232,-0.99491761,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.876,58.855,-5.000],[0.00000000,0.09480904,-0.99549548,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.691,57.651,-3.944],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.264,53.154,0.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.264,53.154,5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.264,53.154,6.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.264,53.154,15.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_584()
    MoveL [[138.937,64.646,6.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.937,64.646,5.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.937,64.646,0.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.751,61.729,-1.827],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.564,58.812,-3.653],[0.00000000,0.48821949,-0.87272088,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.421,56.662,-5.000],[0.00000000,0.48774411,-0.87298664,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.370,55.896,-5.000],[0.00000000,0.48757475,-0.87308125,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[138.342,55.484,-5.000],[0.00000000,0.48757475,-0.87308125,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[138.165,52.840,-5.000],[0.00000000,0.48603101,-0.87394157,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.970,50.197,-5.000],[0.00000000,0.48448575,-0.87479916,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.945,49.856,-5.000],[0.00000000,0.48448575,-0.87479916,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.775,47.554,-5.000],[0.00000000,0.48247247,-0.87591114,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.584,45.254,-5.000],[0.00000000,0.48045664,-0.87701848,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.555,44.916,-5.000],[0.00000000,0.48045664,-0.87701848,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.392,42.953,-5.000],[0.00000000,0.47772170,-0.87851123,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[137.205,40.992,-5.000],[0.00000000,0.47498212,-0.87999545,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.173,40.660,-5.000],[0.00000000,0.47498212,-0.87999545,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.017,39.032,-5.000],[0.00000000,0.47105375,-0.88210451,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[136.891,37.923,-5.000],[0.00000000,0.46836789,-0.88353354,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[136.832,37.407,-4.675],[0.00000000,0.46711602,-0.88419603,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[136.647,35.782,-3.653],[0.00000000,0.46443862,-0.88560531,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[136.443,34.159,-2.631],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,0.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,5.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,6.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,15.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_585()
    MoveL [[133.058,65.021,6.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.058,65.021,5.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.058,65.021,0.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.872,62.104,-1.827],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.686,59.188,-3.653],[0.00000000,0.48821974,-0.87272074,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.542,57.037,-5.000],[0.00000000,0.48774454,-0.87298641,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[132.491,56.272,-5.000],[0.00000000,0.48757524,-0.87308097,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[132.464,55.872,-5.000],[0.00000000,0.48757524,-0.87308097,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[132.289,53.252,-5.000],[0.00000000,0.48603177,-0.87394114,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.096,50.633,-5.000],[0.00000000,0.48448678,-0.87479858,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[132.070,50.284,-5.000],[0.00000000,0.48448678,-0.87479858,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[131.902,48.013,-5.000],[0.00000000,0.48247418,-0.87591019,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.713,45.744,-5.000],[0.00000000,0.48045904,-0.87701717,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[131.684,45.394,-5.000],[0.00000000,0.48045904,-0.87701717,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[131.525,43.475,-5.000],[0.00000000,0.47772611,-0.87850883,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[131.341,41.557,-5.000],[0.00000000,0.47498855,-0.87999197,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[131.307,41.204,-5.000],[0.00000000,0.47498855,-0.87999197,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[131.158,39.640,-5.000],[0.00000000,0.47106741,-0.88209721,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[131.046,38.659,-5.000],[0.00000000,0.46859922,-0.88341087,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[130.980,38.079,-4.635],[0.00000000,0.46713694,-0.88418498,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[130.803,36.518,-3.653],[0.00000000,0.46444909,-0.88559982,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[130.606,34.960,-2.671],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,0.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,5.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,6.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,15.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_586()
    MoveL [[146.867,54.786,6.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.867,54.786,5.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.867,54.786,0.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.004,54.200,-1.827],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.140,53.614,-3.653],[0.00000000,0.13923977,0.99025870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.033,53.164,-5.000],[0.00000000,0.13767902,0.99047690,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.282,53.004,-5.000],[0.00000000,0.13712300,0.99055403,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[136.263,52.573,-5.000],[0.00000000,0.13712300,0.99055403,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.027,51.668,-5.000],[0.00000000,0.13241406,0.99119449,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.809,50.684,-5.000],[0.00000000,0.12770213,0.99181257,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[127.490,50.609,-5.000],[0.00000000,0.12770213,0.99181257,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[123.591,49.699,-5.000],[0.00000000,0.12223293,0.99250144,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.712,48.702,-5.000],[0.00000000,0.11676002,0.99316016,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[119.396,48.621,-5.000],[0.00000000,0.11676002,0.99316016,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[115.834,47.706,-5.000],[0.00000000,0.11033805,0.99389412,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.296,46.699,-5.000],[0.00000000,0.10391147,0.99458655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[111.983,46.610,-5.000],[0.00000000,0.10391147,0.99458655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[108.758,45.692,-5.000],[0.00000000,0.09627681,0.99535460,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.563,44.676,-5.000],[0.00000000,0.08863648,0.99606404,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[105.152,44.545,-5.000],[0.00000000,0.08863648,0.99606404,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[104.421,44.313,-5.000],[0.00000000,0.08748538,0.99616580,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[102.367,43.659,-3.653],[0.00000000,0.08425304,0.99644439,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.598,42.725,-1.827],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,0.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,5.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,6.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,15.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_587()
    MoveL [[145.686,60.557,6.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.686,60.557,5.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.686,60.557,0.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.823,59.971,-1.827],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.960,59.386,-3.653],[0.00000000,0.13923893,0.99025882,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.852,58.936,-5.000],[0.00000000,0.13767755,0.99047710,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[137.102,58.775,-5.000],[0.00000000,0.13712131,0.99055426,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[135.039,58.335,-5.000],[0.00000000,0.13712131,0.99055426,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.744,57.418,-5.000],[0.00000000,0.13241192,0.99119478,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.467,56.419,-5.000],[0.00000000,0.12769953,0.99181290,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[126.158,56.347,-5.000],[0.00000000,0.12769953,0.99181290,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[122.190,55.421,-5.000],[0.00000000,0.12222959,0.99250185,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.244,54.407,-5.000],[0.00000000,0.11675593,0.99316064,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[117.940,54.329,-5.000],[0.00000000,0.11675593,0.99316064,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[114.297,53.393,-5.000],[0.00000000,0.11033267,0.99389471,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.680,52.363,-5.000],[0.00000000,0.10390480,0.99458725,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[110.383,52.279,-5.000],[0.00000000,0.10390480,0.99458725,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[107.063,51.334,-5.000],[0.00000000,0.09626784,0.99535547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.773,50.287,-5.000],[0.00000000,0.08862520,0.99606504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[103.268,50.127,-5.000],[0.00000000,0.08862520,0.99606504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[102.536,49.894,-5.000],[0.00000000,0.08747558,0.99616666,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[100.483,49.241,-3.653],[0.00000000,0.08424740,0.99644487,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.714,48.306,-1.827],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,0.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,5.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,6.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,15.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_588()
    MoveL [[108.553,82.044,6.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.553,82.044,5.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.553,82.044,0.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.011,85.800,-3.227],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[104.543,86.296,-3.653],[0.00000000,0.60788410,0.79402576,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[104.082,86.798,-4.079],[0.00000000,0.61051287,0.79200633,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[104.078,86.802,-4.082],[0.00000000,0.61051287,0.79200633,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[103.620,87.300,-4.505],[0.00000000,0.61580356,0.78789972,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[103.176,87.811,-4.928],[0.00000000,0.62106662,0.78375777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[103.173,87.814,-4.931],[0.00000000,0.62106662,0.78375777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[103.101,87.897,-5.000],[0.00000000,0.62193572,0.78306830,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[102.732,88.321,-5.000],[0.00000000,0.62636554,0.77952948,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[102.305,88.840,-5.000],[0.00000000,0.63163566,0.77526537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[102.302,88.843,-5.000],[0.00000000,0.63163566,0.77526537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[101.877,89.359,-5.000],[0.00000000,0.63693311,0.77091907,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[101.467,89.886,-5.000],[0.00000000,0.64220065,0.76653658,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[101.465,89.889,-5.000],[0.00000000,0.64220065,0.76653658,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[101.056,90.414,-5.000],[0.00000000,0.64748668,0.76207677,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[100.662,90.949,-5.000],[0.00000000,0.65274174,0.75758051,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[100.661,90.951,-5.000],[0.00000000,0.65274174,0.75758051,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[100.269,91.485,-5.000],[0.00000000,0.65800624,0.75301247,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[99.891,92.029,-5.000],[0.00000000,0.66323878,0.74840786,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[99.890,92.031,-5.000],[0.00000000,0.66323878,0.74840786,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[99.514,92.573,-5.000],[0.00000000,0.66847159,0.74373768,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[99.154,93.126,-5.000],[0.00000000,0.67367151,0.73903091,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[99.153,93.127,-5.000],[0.00000000,0.67367151,0.73903091,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[98.793,93.679,-5.000],[0.00000000,0.67886251,0.73426541,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[98.449,94.240,-5.000],[0.00000000,0.68401980,0.72946344,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[98.449,94.241,-5.000],[0.00000000,0.68401980,0.72946344,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[98.105,94.802,-5.000],[0.00000000,0.68915903,0.72461013,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[97.778,95.372,-5.000],[0.00000000,0.69426382,0.71972060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[97.778,95.372,-5.000],[0.00000000,0.69426382,0.71972060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[97.450,95.942,-5.000],[0.00000000,0.69934158,0.71478763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[97.139,96.521,-5.000],[0.00000000,0.70438429,0.70981883,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[96.828,97.100,-5.000],[0.00000000,0.70939126,0.70481490,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[96.533,97.687,-5.000],[0.00000000,0.71436267,0.69977566,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[96.533,97.688,-5.000],[0.00000000,0.71436267,0.69977566,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[96.238,98.275,-5.000],[0.00000000,0.71928999,0.69470995,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[95.960,98.871,-5.000],[0.00000000,0.72418139,0.68960954,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[95.960,98.872,-5.000],[0.00000000,0.72418139,0.68960954,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[95.681,99.469,-5.000],[0.00000000,0.72902075,0.68449160,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[95.420,100.073,-5.000],[0.00000000,0.73382395,0.67933969,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[95.419,100.075,-5.000],[0.00000000,0.73382395,0.67933969,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[95.157,100.681,-5.000],[0.00000000,0.73856770,0.67417932,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[94.912,101.294,-5.000],[0.00000000,0.74327516,0.66898582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[94.911,101.296,-5.000],[0.00000000,0.74327516,0.66898582,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[94.665,101.911,-5.000],[0.00000000,0.74791634,0.66379300,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[94.488,102.392,-5.000],[0.00000000,0.75148413,0.65975117,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[94.436,102.532,-4.906],[0.00000000,0.75252123,0.65856799,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[94.435,102.535,-4.905],[0.00000000,0.75252123,0.65856799,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[94.206,103.159,-4.489],[0.00000000,0.75705362,0.65335275,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[93.993,103.790,-4.073],[0.00000000,0.76154987,0.64810632,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[93.992,103.793,-4.071],[0.00000000,0.76154987,0.64810632,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[93.779,104.427,-3.653],[0.00000000,0.76376871,0.64549002,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[93.574,105.063,-3.235],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,0.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,5.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,6.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,15.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_589()
    MoveL [[104.268,78.002,6.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.268,78.002,5.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.268,78.002,0.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.779,81.701,-3.178],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[100.257,82.254,-3.653],[0.00000000,0.60788508,0.79402502,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[99.743,82.814,-4.128],[0.00000000,0.61051481,0.79200484,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[99.740,82.817,-4.131],[0.00000000,0.61051481,0.79200484,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[99.229,83.374,-4.603],[0.00000000,0.61580542,0.78789827,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[98.812,83.853,-5.000],[0.00000000,0.62022371,0.78442498,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[98.732,83.944,-5.000],[0.00000000,0.62106840,0.78375636,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[98.730,83.947,-5.000],[0.00000000,0.62106840,0.78375636,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[98.236,84.515,-5.000],[0.00000000,0.62636723,0.77952812,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.758,85.096,-5.000],[0.00000000,0.63163727,0.77526406,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[97.756,85.098,-5.000],[0.00000000,0.63163727,0.77526406,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[97.279,85.677,-5.000],[0.00000000,0.63693461,0.77091783,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[96.819,86.268,-5.000],[0.00000000,0.64220205,0.76653540,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[96.817,86.270,-5.000],[0.00000000,0.64220205,0.76653540,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[96.359,86.859,-5.000],[0.00000000,0.64748798,0.76207567,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[95.916,87.461,-5.000],[0.00000000,0.65274293,0.75757948,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[95.915,87.463,-5.000],[0.00000000,0.65274293,0.75757948,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[95.474,88.062,-5.000],[0.00000000,0.65800732,0.75301153,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[95.050,88.674,-5.000],[0.00000000,0.66323974,0.74840701,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[95.049,88.676,-5.000],[0.00000000,0.66323974,0.74840701,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[94.626,89.286,-5.000],[0.00000000,0.66847243,0.74373692,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[94.220,89.908,-5.000],[0.00000000,0.67367224,0.73903025,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[94.220,89.909,-5.000],[0.00000000,0.67367224,0.73903025,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[93.815,90.531,-5.000],[0.00000000,0.67886311,0.73426485,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[93.427,91.163,-5.000],[0.00000000,0.68402028,0.72946299,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[93.427,91.163,-5.000],[0.00000000,0.68402028,0.72946299,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[93.040,91.795,-5.000],[0.00000000,0.68915938,0.72460979,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[92.671,92.438,-5.000],[0.00000000,0.69426405,0.71972038,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[92.670,92.438,-5.000],[0.00000000,0.69426405,0.71972038,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[92.301,93.080,-5.000],[0.00000000,0.69934169,0.71478752,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[91.951,93.732,-5.000],[0.00000000,0.70438428,0.70981884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[91.600,94.385,-5.000],[0.00000000,0.70939112,0.70481504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[91.268,95.047,-5.000],[0.00000000,0.71436242,0.69977591,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[91.268,95.047,-5.000],[0.00000000,0.71436242,0.69977591,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[90.936,95.709,-5.000],[0.00000000,0.71928963,0.69471032,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[90.623,96.381,-5.000],[0.00000000,0.72418091,0.68961004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[90.622,96.382,-5.000],[0.00000000,0.72418091,0.68961004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[90.309,97.054,-5.000],[0.00000000,0.72902017,0.68449222,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[90.014,97.734,-5.000],[0.00000000,0.73382326,0.67934043,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[90.014,97.736,-5.000],[0.00000000,0.73382326,0.67934043,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[89.718,98.417,-5.000],[0.00000000,0.73856691,0.67418018,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[89.443,99.107,-5.000],[0.00000000,0.74327428,0.66898680,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[89.442,99.109,-5.000],[0.00000000,0.74327428,0.66898680,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[89.165,99.800,-5.000],[0.00000000,0.74791537,0.66379410,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[88.908,100.499,-5.000],[0.00000000,0.75252018,0.65856919,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[88.908,100.501,-5.000],[0.00000000,0.75252018,0.65856919,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[88.876,100.587,-5.000],[0.00000000,0.75307633,0.65793316,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[88.650,101.202,-4.590],[0.00000000,0.75705249,0.65335406,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[88.411,101.910,-4.123],[0.00000000,0.76154866,0.64810774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[88.410,101.913,-4.122],[0.00000000,0.76154866,0.64810774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[88.171,102.623,-3.653],[0.00000000,0.76376811,0.64549073,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[87.942,103.337,-3.185],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,0.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,5.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,6.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,15.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_590()
    MoveL [[82.259,98.292,6.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.259,98.292,5.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.259,98.292,0.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.309,101.958,-2.941],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[78.595,102.846,-3.653],[0.00000000,0.64091738,0.76760987,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[77.903,103.752,-4.366],[0.00000000,0.64574375,0.76355419,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[77.287,104.559,-5.000],[0.00000000,0.65395916,0.75652985,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[77.211,104.658,-5.000],[0.00000000,0.65496683,0.75565763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[76.564,105.597,-5.000],[0.00000000,0.66409334,0.74764967,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[76.544,105.625,-5.000],[0.00000000,0.66409334,0.74764967,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[75.877,106.592,-5.000],[0.00000000,0.67266581,0.73994642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[75.255,107.589,-5.000],[0.00000000,0.68114894,0.73214488,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[75.236,107.621,-5.000],[0.00000000,0.68114894,0.73214488,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[74.594,108.649,-5.000],[0.00000000,0.68909525,0.72467077,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[73.998,109.705,-5.000],[0.00000000,0.69695957,0.71711043,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[73.979,109.740,-5.000],[0.00000000,0.69695957,0.71711043,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[73.363,110.830,-5.000],[0.00000000,0.70431071,0.70989184,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[72.793,111.945,-5.000],[0.00000000,0.71158710,0.70259790,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[72.774,111.983,-5.000],[0.00000000,0.71158710,0.70259790,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[72.184,113.135,-5.000],[0.00000000,0.71837819,0.69565277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[71.640,114.309,-5.000],[0.00000000,0.72510151,0.68864200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[71.621,114.350,-5.000],[0.00000000,0.72510151,0.68864200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[71.058,115.564,-5.000],[0.00000000,0.73136988,0.68198101,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[70.540,116.799,-5.000],[0.00000000,0.73757706,0.67526297,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[70.522,116.841,-5.000],[0.00000000,0.73757706,0.67526297,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[69.987,118.119,-5.000],[0.00000000,0.74336068,0.66889080,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[69.495,119.413,-5.000],[0.00000000,0.74908925,0.66246909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[69.478,119.458,-5.000],[0.00000000,0.74908925,0.66246909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[68.969,120.798,-5.000],[0.00000000,0.75442562,0.65638554,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[68.504,122.153,-5.000],[0.00000000,0.75971259,0.65025901,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[68.488,122.199,-5.000],[0.00000000,0.75971259,0.65025901,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[68.007,123.601,-5.000],[0.00000000,0.76463792,0.64446013,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[67.738,124.471,-5.000],[0.00000000,0.76764196,0.64087895,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[67.569,125.017,-4.643],[0.00000000,0.76951899,0.63862394,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[67.554,125.066,-4.611],[0.00000000,0.76951899,0.63862394,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[67.101,126.530,-3.653],[0.00000000,0.77183230,0.63582616,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[66.669,128.000,-2.695],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,0.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,5.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,6.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,15.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_591()
    MoveL [[77.669,94.600,6.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.669,94.600,5.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.669,94.600,0.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.812,98.151,-2.849],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[74.005,99.154,-3.653],[0.00000000,0.64091032,0.76761577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[73.224,100.176,-4.457],[0.00000000,0.64572972,0.76356606,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[72.697,100.866,-5.000],[0.00000000,0.65196459,0.75824942,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[72.443,101.199,-5.000],[0.00000000,0.65495333,0.75566933,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[71.713,102.258,-5.000],[0.00000000,0.66408038,0.74766119,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[71.697,102.280,-5.000],[0.00000000,0.66408038,0.74766119,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[70.951,103.362,-5.000],[0.00000000,0.67265349,0.73995763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[70.256,104.477,-5.000],[0.00000000,0.68113724,0.73215577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[70.240,104.503,-5.000],[0.00000000,0.68113724,0.73215577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[69.528,105.644,-5.000],[0.00000000,0.68908423,0.72468126,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[68.867,106.814,-5.000],[0.00000000,0.69694921,0.71712049,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[68.851,106.843,-5.000],[0.00000000,0.69694921,0.71712049,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[68.174,108.042,-5.000],[0.00000000,0.70430102,0.70990145,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[67.547,109.268,-5.000],[0.00000000,0.71157806,0.70260705,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[67.531,109.299,-5.000],[0.00000000,0.71157806,0.70260705,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[66.888,110.557,-5.000],[0.00000000,0.71836979,0.69566145,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[66.294,111.838,-5.000],[0.00000000,0.72509372,0.68865020,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[66.278,111.872,-5.000],[0.00000000,0.72509372,0.68865020,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[65.669,113.187,-5.000],[0.00000000,0.73136266,0.68198875,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[65.108,114.524,-5.000],[0.00000000,0.73757040,0.67527024,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[65.092,114.561,-5.000],[0.00000000,0.73757040,0.67527024,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[64.516,115.934,-5.000],[0.00000000,0.74335453,0.66889763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[63.987,117.327,-5.000],[0.00000000,0.74908361,0.66247547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[63.972,117.366,-5.000],[0.00000000,0.74908361,0.66247547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[63.429,118.797,-5.000],[0.00000000,0.75442042,0.65639152,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[62.932,120.245,-5.000],[0.00000000,0.75970782,0.65026458,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[62.918,120.286,-5.000],[0.00000000,0.75970782,0.65026458,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[62.407,121.776,-5.000],[0.00000000,0.76463354,0.64446533,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[62.086,122.812,-5.000],[0.00000000,0.76800013,0.64044968,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[61.941,123.280,-4.694],[0.00000000,0.76951498,0.63862876,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[61.928,123.323,-4.665],[0.00000000,0.76951498,0.63862876,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[61.449,124.870,-3.653],[0.00000000,0.77183031,0.63582858,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[60.993,126.424,-2.641],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,0.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,5.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,6.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,15.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_592()
    MoveL [[54.621,127.702,6.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.621,127.702,5.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.621,127.702,0.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.886,130.530,-1.827],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.150,133.358,-3.653],[0.00000000,0.77981504,0.62600999,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.553,135.429,-5.000],[0.00000000,0.77680997,0.62973508,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[52.340,136.167,-5.000],[0.00000000,0.77573529,0.63105844,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[51.741,138.248,-5.000],[0.00000000,0.77573529,0.63105844,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.332,143.138,-5.000],[0.00000000,0.76751683,0.64102880,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.672,147.949,-5.000],[0.00000000,0.75917023,0.65089213,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[48.665,147.969,-5.000],[0.00000000,0.75917023,0.65089213,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[46.999,152.799,-5.000],[0.00000000,0.75078722,0.66054413,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.087,157.539,-5.000],[0.00000000,0.74228150,0.67008818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[45.074,157.572,-5.000],[0.00000000,0.74228150,0.67008818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[43.150,162.344,-5.000],[0.00000000,0.73379041,0.67937592,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.987,167.013,-5.000],[0.00000000,0.72518311,0.68855607,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.012,169.119,-5.000],[0.00000000,0.72518311,0.68855607,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[39.689,169.816,-5.000],[0.00000000,0.72406121,0.68973572,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[38.784,171.771,-3.653],[0.00000000,0.72090125,0.69303779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.490,174.392,-1.827],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,0.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,5.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,6.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,15.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_593()
    MoveL [[60.322,129.185,6.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.322,129.185,5.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.322,129.185,0.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.586,132.013,-1.827],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.850,134.842,-3.653],[0.00000000,0.77981520,0.62600979,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.254,136.912,-5.000],[0.00000000,0.77681025,0.62973473,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.041,137.650,-5.000],[0.00000000,0.77573562,0.63105804,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.399,139.878,-5.000],[0.00000000,0.77573562,0.63105804,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.948,144.915,-5.000],[0.00000000,0.76751731,0.64102822,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.239,149.870,-5.000],[0.00000000,0.75917088,0.65089137,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[54.232,149.889,-5.000],[0.00000000,0.75917088,0.65089137,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[52.516,154.863,-5.000],[0.00000000,0.75078802,0.66054322,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.548,159.742,-5.000],[0.00000000,0.74228246,0.67008712,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[50.536,159.774,-5.000],[0.00000000,0.74228246,0.67008712,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[48.555,164.684,-5.000],[0.00000000,0.73379151,0.67937473,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.330,169.489,-5.000],[0.00000000,0.72518435,0.68855477,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.294,171.727,-5.000],[0.00000000,0.72518435,0.68855477,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.972,172.423,-5.000],[0.00000000,0.72406229,0.68973459,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.066,174.379,-3.653],[0.00000000,0.72090188,0.69303714,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.773,176.999,-1.827],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,0.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,5.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,6.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,15.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_594()
    MoveL [[68.688,179.972,6.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.688,179.972,5.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.688,179.972,0.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.641,177.050,-1.827],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.595,174.128,-3.653],[0.00000000,0.86044859,0.50953727,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.560,171.973,-5.000],[0.00000000,0.86046832,0.50950395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[68.548,171.206,-5.000],[0.00000000,0.86047535,0.50949208,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[68.536,170.494,-5.000],[0.00000000,0.86047535,0.50949208,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[68.489,167.542,-5.000],[0.00000000,0.86053814,0.50938601,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.440,164.590,-5.000],[0.00000000,0.86060093,0.50927993,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[68.434,164.249,-5.000],[0.00000000,0.86060093,0.50927993,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[68.391,161.638,-5.000],[0.00000000,0.86068010,0.50914611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.346,159.027,-5.000],[0.00000000,0.86075926,0.50901228,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[68.340,158.686,-5.000],[0.00000000,0.86075926,0.50901228,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[68.301,156.416,-5.000],[0.00000000,0.86086219,0.50883818,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.260,154.146,-5.000],[0.00000000,0.86096508,0.50866406,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[68.253,153.805,-5.000],[0.00000000,0.86096508,0.50866406,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[68.219,151.876,-5.000],[0.00000000,0.86110434,0.50842828,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[68.186,150.171,-5.000],[0.00000000,0.86122731,0.50821996,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[68.182,149.946,-4.859],[0.00000000,0.86124353,0.50819246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[68.145,148.017,-3.653],[0.00000000,0.86133335,0.50804021,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.106,146.087,-2.447],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,0.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,5.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,6.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,15.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_595()
    MoveL [[62.798,180.066,6.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.798,180.066,5.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.798,180.066,0.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.752,177.144,-1.827],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.705,174.222,-3.653],[0.00000000,0.86044859,0.50953727,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.670,172.067,-5.000],[0.00000000,0.86046832,0.50950395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[62.658,171.300,-5.000],[0.00000000,0.86047535,0.50949208,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[62.646,170.589,-5.000],[0.00000000,0.86047535,0.50949208,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[62.599,167.638,-5.000],[0.00000000,0.86053814,0.50938601,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.550,164.688,-5.000],[0.00000000,0.86060092,0.50927993,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[62.544,164.347,-5.000],[0.00000000,0.86060092,0.50927993,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[62.501,161.738,-5.000],[0.00000000,0.86068010,0.50914612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.456,159.129,-5.000],[0.00000000,0.86075925,0.50901229,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[62.450,158.787,-5.000],[0.00000000,0.86075925,0.50901229,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[62.411,156.520,-5.000],[0.00000000,0.86086218,0.50883819,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.370,154.252,-5.000],[0.00000000,0.86096507,0.50866408,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[62.364,153.911,-5.000],[0.00000000,0.86096507,0.50866408,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[62.329,151.985,-5.000],[0.00000000,0.86110432,0.50842831,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[62.296,150.288,-5.000],[0.00000000,0.86122697,0.50822053,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[62.292,150.059,-4.857],[0.00000000,0.86124350,0.50819251,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[62.255,148.133,-3.653],[0.00000000,0.86133334,0.50804023,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.217,146.208,-2.449],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,0.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,5.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,6.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,15.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_596()
    MoveL [[80.180,159.490,6.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.180,159.490,5.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.180,159.490,0.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.488,160.627,-1.827],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.796,161.763,-3.653],[0.00000000,0.43238605,0.90168859,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.826,162.638,-5.000],[0.00000000,0.43546348,0.90020640,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[72.125,162.950,-5.000],[0.00000000,0.43655842,0.89967591,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[70.900,163.494,-5.000],[0.00000000,0.43655842,0.89967591,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[67.498,165.005,-5.000],[0.00000000,0.44574570,0.89515963,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.161,166.655,-5.000],[0.00000000,0.45488627,0.89054954,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[63.924,166.772,-5.000],[0.00000000,0.45488627,0.89054954,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[60.824,168.304,-5.000],[0.00000000,0.46530467,0.88515059,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.798,169.980,-5.000],[0.00000000,0.47565901,0.87962976,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[56.201,170.865,-5.000],[0.00000000,0.47565901,0.87962976,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[54.773,171.656,-5.000],[0.00000000,0.48439632,0.87484868,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[53.378,172.504,-5.000],[0.00000000,0.49308557,0.86998082,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[53.324,172.536,-5.000],[0.00000000,0.49308557,0.86998082,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[51.982,173.351,-5.000],[0.00000000,0.49939243,0.86637590,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[50.665,174.204,-5.000],[0.00000000,0.50567294,0.86272526,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[50.613,174.238,-5.000],[0.00000000,0.50567294,0.86272526,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[49.348,175.057,-5.000],[0.00000000,0.51240314,0.85874503,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[48.110,175.916,-5.000],[0.00000000,0.51910201,0.85471229,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[48.060,175.951,-5.000],[0.00000000,0.51910201,0.85471229,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[46.871,176.775,-5.000],[0.00000000,0.52628241,0.85030984,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[45.710,177.638,-5.000],[0.00000000,0.53342548,0.84584707,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[45.663,177.674,-5.000],[0.00000000,0.53342548,0.84584707,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[44.550,178.502,-5.000],[0.00000000,0.54108140,0.84097023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[43.468,179.370,-5.000],[0.00000000,0.54869273,0.83602410,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[43.423,179.406,-5.000],[0.00000000,0.54869273,0.83602410,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[42.385,180.239,-5.000],[0.00000000,0.55684641,0.83061548,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[42.004,180.570,-5.000],[0.00000000,0.55992896,0.82854062,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[41.381,181.111,-4.484],[0.00000000,0.56494677,0.82512735,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[40.377,181.983,-3.653],[0.00000000,0.56921213,0.82219070,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[39.391,182.876,-2.822],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,0.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,5.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,6.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,15.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_597()
    MoveL [[77.889,154.063,6.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.889,154.063,5.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.889,154.063,0.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[75.197,155.200,-1.827],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.504,156.337,-3.653],[0.00000000,0.43238999,0.90168670,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.535,157.212,-5.000],[0.00000000,0.43547032,0.90020309,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[69.833,157.523,-5.000],[0.00000000,0.43656628,0.89967210,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[68.521,158.106,-5.000],[0.00000000,0.43656628,0.89967210,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[65.001,159.670,-5.000],[0.00000000,0.44575531,0.89515485,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.548,161.377,-5.000],[0.00000000,0.45489761,0.89054375,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[61.328,161.485,-5.000],[0.00000000,0.45489761,0.89054375,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[58.095,163.083,-5.000],[0.00000000,0.46531860,0.88514327,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.940,164.832,-5.000],[0.00000000,0.47567548,0.87962085,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[53.285,165.748,-5.000],[0.00000000,0.47567548,0.87962085,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[51.785,166.580,-5.000],[0.00000000,0.48440725,0.87484262,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[50.319,167.470,-5.000],[0.00000000,0.49309103,0.86997772,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[50.270,167.500,-5.000],[0.00000000,0.49309103,0.86997772,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[48.853,168.360,-5.000],[0.00000000,0.49939846,0.86637243,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[47.462,169.262,-5.000],[0.00000000,0.50567952,0.86272140,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[47.415,169.292,-5.000],[0.00000000,0.50567952,0.86272140,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[46.070,170.163,-5.000],[0.00000000,0.51241040,0.85874069,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[44.753,171.076,-5.000],[0.00000000,0.51910995,0.85470747,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[44.709,171.107,-5.000],[0.00000000,0.51910995,0.85470747,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[43.435,171.990,-5.000],[0.00000000,0.52629115,0.85030443,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[42.192,172.915,-5.000],[0.00000000,0.53343501,0.84584106,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[42.151,172.945,-5.000],[0.00000000,0.53343501,0.84584106,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[40.949,173.840,-5.000],[0.00000000,0.54109186,0.84096349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[39.780,174.778,-5.000],[0.00000000,0.54870412,0.83601662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[39.742,174.808,-5.000],[0.00000000,0.54870412,0.83601662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[38.612,175.715,-5.000],[0.00000000,0.55685887,0.83060713,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[38.050,176.204,-5.000],[0.00000000,0.56102579,0.82779832,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[37.517,176.666,-4.559],[0.00000000,0.56496029,0.82511809,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[36.423,177.617,-3.653],[0.00000000,0.56921887,0.82218604,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[35.348,178.590,-2.747],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,0.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,5.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,6.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,15.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_598()
    MoveL [[31.159,205.396,6.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.159,205.396,5.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.159,205.396,0.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.579,209.180,-2.563],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.907,210.790,-3.653],[0.00000000,0.74120915,0.67127415,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.264,212.412,-4.744],[0.00000000,0.74423596,0.66791679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[28.113,212.793,-5.000],[0.00000000,0.74560673,0.66638623,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[27.621,214.034,-5.000],[0.00000000,0.75004424,0.66138766,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[27.035,215.677,-5.000],[0.00000000,0.75579524,0.65480803,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[27.022,215.712,-5.000],[0.00000000,0.75579524,0.65480803,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[26.424,217.391,-5.000],[0.00000000,0.76122863,0.64848360,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[25.882,219.088,-5.000],[0.00000000,0.76660909,0.64211409,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[25.870,219.126,-5.000],[0.00000000,0.76660909,0.64211409,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[25.315,220.861,-5.000],[0.00000000,0.77168751,0.63600188,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[24.817,222.612,-5.000],[0.00000000,0.77671719,0.62984951,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[24.805,222.652,-5.000],[0.00000000,0.77671719,0.62984951,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[24.295,224.443,-5.000],[0.00000000,0.78146123,0.62395380,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[23.840,226.249,-5.000],[0.00000000,0.78616053,0.61802235,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.829,226.291,-5.000],[0.00000000,0.78616053,0.61802235,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.363,228.139,-5.000],[0.00000000,0.79059094,0.61234464,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[22.950,230.000,-5.000],[0.00000000,0.79498035,0.60663518,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[22.940,230.043,-5.000],[0.00000000,0.79498035,0.60663518,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[22.518,231.948,-5.000],[0.00000000,0.80109495,0.59853729,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[22.173,233.867,-5.000],[0.00000000,0.80712706,0.59037777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[21.605,237.027,-5.000],[0.00000000,0.80712706,0.59037777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[21.470,237.782,-5.000],[0.00000000,0.80811158,0.58902944,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[21.089,239.903,-3.653],[0.00000000,0.81086355,0.58523526,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.645,242.792,-1.827],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,0.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,5.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,6.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,15.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_599()
    MoveL [[36.595,207.666,6.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.595,207.666,5.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.595,207.666,0.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.975,211.547,-2.629],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[34.343,213.060,-3.653],[0.00000000,0.74121129,0.67127180,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[33.739,214.584,-4.678],[0.00000000,0.74424020,0.66791206,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[33.549,215.063,-5.000],[0.00000000,0.74607290,0.66586428,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[33.134,216.108,-5.000],[0.00000000,0.75004827,0.66138309,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[32.584,217.652,-5.000],[0.00000000,0.75579906,0.65480362,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[32.570,217.692,-5.000],[0.00000000,0.75579906,0.65480362,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[32.005,219.275,-5.000],[0.00000000,0.76123223,0.64847936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[31.493,220.877,-5.000],[0.00000000,0.76661249,0.64211003,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[31.480,220.919,-5.000],[0.00000000,0.76661249,0.64211003,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[30.955,222.563,-5.000],[0.00000000,0.77169071,0.63599799,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[30.482,224.222,-5.000],[0.00000000,0.77672020,0.62984580,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[30.470,224.266,-5.000],[0.00000000,0.77672020,0.62984580,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[29.985,225.970,-5.000],[0.00000000,0.78146406,0.62395026,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[29.551,227.687,-5.000],[0.00000000,0.78616317,0.61801899,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[29.540,227.733,-5.000],[0.00000000,0.78616317,0.61801899,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[29.095,229.497,-5.000],[0.00000000,0.79059341,0.61234145,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[28.701,231.272,-5.000],[0.00000000,0.79498266,0.60663215,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[28.690,231.320,-5.000],[0.00000000,0.79498266,0.60663215,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[28.286,233.144,-5.000],[0.00000000,0.80109988,0.59853068,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[27.956,234.982,-5.000],[0.00000000,0.80713455,0.59036753,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[27.428,237.920,-5.000],[0.00000000,0.80713455,0.59036753,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.292,238.676,-5.000],[0.00000000,0.80811807,0.58902053,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[26.911,240.797,-3.653],[0.00000000,0.81086726,0.58523011,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.468,243.686,-1.827],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,0.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,5.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,6.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,15.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_600()
    MoveL [[24.551,244.424,6.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.551,244.424,5.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.551,244.424,0.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.169,240.446,-2.684],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[26.753,239.010,-3.653],[0.00000000,0.74410918,0.66805802,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[27.313,237.563,-4.622],[0.00000000,0.74691023,0.66492489,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[27.532,237.000,-5.000],[0.00000000,0.74900734,0.66256170,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[27.873,236.117,-5.000],[0.00000000,0.75227881,0.65884489,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[28.386,234.654,-5.000],[0.00000000,0.75759791,0.65272154,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[28.398,234.621,-5.000],[0.00000000,0.75759791,0.65272154,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[28.922,233.125,-5.000],[0.00000000,0.76261687,0.64685045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[29.400,231.613,-5.000],[0.00000000,0.76759033,0.64094078,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[29.411,231.579,-5.000],[0.00000000,0.76759033,0.64094078,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[29.899,230.033,-5.000],[0.00000000,0.77228065,0.63528151,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[30.342,228.473,-5.000],[0.00000000,0.77692924,0.62958792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[30.353,228.437,-5.000],[0.00000000,0.77692924,0.62958792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[30.806,226.841,-5.000],[0.00000000,0.78131182,0.62414088,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[31.214,225.232,-5.000],[0.00000000,0.78565621,0.61866334,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[31.224,225.195,-5.000],[0.00000000,0.78565621,0.61866334,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[31.642,223.549,-5.000],[0.00000000,0.78975152,0.61342688,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[32.016,221.892,-5.000],[0.00000000,0.79381192,0.60816333,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[32.025,221.853,-5.000],[0.00000000,0.79381192,0.60816333,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[32.408,220.157,-5.000],[0.00000000,0.79946961,0.60070653,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[32.728,218.448,-5.000],[0.00000000,0.80505726,0.59319711,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[33.195,215.946,-5.000],[0.00000000,0.80505726,0.59319711,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[33.336,215.191,-5.000],[0.00000000,0.80596958,0.59195695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[33.732,213.073,-3.653],[0.00000000,0.80852069,0.58846775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.201,210.188,-1.827],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,0.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,5.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,6.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,15.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_601()
    MoveL [[19.095,242.205,6.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.095,242.205,5.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.095,242.205,0.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.749,238.136,-2.745],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[21.297,236.790,-3.653],[0.00000000,0.74411135,0.66805561,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[21.821,235.435,-4.561],[0.00000000,0.74691455,0.66492004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[22.075,234.781,-5.000],[0.00000000,0.74951440,0.66198804,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.346,234.081,-5.000],[0.00000000,0.75228289,0.65884023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.827,232.709,-5.000],[0.00000000,0.75760174,0.65271709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[22.839,232.672,-5.000],[0.00000000,0.75760174,0.65271709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.333,231.264,-5.000],[0.00000000,0.76262047,0.64684621,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[23.783,229.841,-5.000],[0.00000000,0.76759371,0.64093674,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.795,229.803,-5.000],[0.00000000,0.76759371,0.64093674,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[24.257,228.341,-5.000],[0.00000000,0.77228381,0.63527767,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[24.675,226.867,-5.000],[0.00000000,0.77693220,0.62958428,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[24.687,226.826,-5.000],[0.00000000,0.77693220,0.62958428,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[25.117,225.312,-5.000],[0.00000000,0.78131458,0.62413742,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[25.505,223.785,-5.000],[0.00000000,0.78565878,0.61866007,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[25.515,223.743,-5.000],[0.00000000,0.78565878,0.61866007,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[25.914,222.175,-5.000],[0.00000000,0.78975392,0.61342379,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[26.270,220.597,-5.000],[0.00000000,0.79381416,0.60816040,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[26.280,220.554,-5.000],[0.00000000,0.79381416,0.60816040,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[26.646,218.932,-5.000],[0.00000000,0.79947437,0.60070020,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[26.952,217.298,-5.000],[0.00000000,0.80506448,0.59318731,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[27.381,215.000,-5.000],[0.00000000,0.80506448,0.59318731,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.522,214.245,-5.000],[0.00000000,0.80597584,0.59194843,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.918,212.127,-3.653],[0.00000000,0.80852427,0.58846283,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.387,209.242,-1.827],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,0.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,5.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,6.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,15.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_602()
    MoveL [[20.197,220.550,6.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.197,220.550,5.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.197,220.550,0.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.008,224.510,-3.177],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[16.531,225.103,-3.653],[0.00000000,0.63849280,0.76962779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[16.061,225.702,-4.129],[0.00000000,0.64106535,0.76748629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[15.592,226.302,-4.605],[0.00000000,0.64607868,0.76327082,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[15.215,226.809,-5.000],[0.00000000,0.65021810,0.75974760,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[15.138,226.913,-5.000],[0.00000000,0.65106429,0.75902259,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[15.132,226.921,-5.000],[0.00000000,0.65106429,0.75902259,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[14.673,227.541,-5.000],[0.00000000,0.65821130,0.75283324,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[14.237,228.177,-5.000],[0.00000000,0.66529947,0.74657660,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[13.784,228.839,-5.000],[0.00000000,0.66529947,0.74657660,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[12.894,230.137,-5.000],[0.00000000,0.67416008,0.73858526,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[12.068,231.476,-5.000],[0.00000000,0.68292470,0.73048877,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[12.045,231.514,-5.000],[0.00000000,0.68292470,0.73048877,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[11.195,232.891,-5.000],[0.00000000,0.69104500,0.72281174,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[10.408,234.305,-5.000],[0.00000000,0.69907900,0.71504444,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[10.385,234.347,-5.000],[0.00000000,0.69907900,0.71504444,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[9.574,235.803,-5.000],[0.00000000,0.70651075,0.70770231,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[8.825,237.291,-5.000],[0.00000000,0.71386540,0.70028294,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[8.802,237.337,-5.000],[0.00000000,0.71386540,0.70028294,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[8.030,238.871,-5.000],[0.00000000,0.72066248,0.69328608,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[7.318,240.434,-5.000],[0.00000000,0.72739099,0.68622325,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[7.296,240.484,-5.000],[0.00000000,0.72739099,0.68622325,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[6.561,242.096,-5.000],[0.00000000,0.73360706,0.67957390,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[6.415,242.451,-5.000],[0.00000000,0.73494592,0.67812572,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[5.886,243.734,-4.133],[0.00000000,0.73976235,0.67286824,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[5.865,243.787,-4.097],[0.00000000,0.73976235,0.67286824,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[5.168,245.478,-2.954],[0.00000000,0.74544925,0.66656238,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.529,247.191,-1.811],[0.00000000,0.75108241,0.66020846,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[4.015,248.570,-0.891],[0.00000000,0.75108241,0.66020846,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[3.849,249.016,-0.594],[0.00000000,0.74793230,0.66377502,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[3.674,249.458,-0.297],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,0.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,5.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,6.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,15.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_603()
    MoveL [[24.785,224.245,6.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.785,224.245,5.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.785,224.245,0.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[21.548,228.265,-3.226],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[21.119,228.797,-3.653],[0.00000000,0.63849485,0.76962609,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[20.698,229.335,-4.080],[0.00000000,0.64106944,0.76748288,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[20.277,229.873,-4.507],[0.00000000,0.64608266,0.76326745,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[19.869,230.421,-4.934],[0.00000000,0.65106816,0.75901927,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[19.862,230.431,-4.942],[0.00000000,0.65106816,0.75901927,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[19.807,230.506,-5.000],[0.00000000,0.65203208,0.75819138,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[19.448,230.990,-5.000],[0.00000000,0.65822031,0.75282536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[19.055,231.563,-5.000],[0.00000000,0.66531354,0.74656406,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[18.641,232.168,-5.000],[0.00000000,0.66531354,0.74656406,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[17.834,233.347,-5.000],[0.00000000,0.67417319,0.73857330,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[17.084,234.562,-5.000],[0.00000000,0.68293687,0.73047740,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[17.056,234.608,-5.000],[0.00000000,0.68293687,0.73047740,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[16.278,235.869,-5.000],[0.00000000,0.69105625,0.72280098,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[15.557,237.164,-5.000],[0.00000000,0.69908935,0.71503432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[15.529,237.214,-5.000],[0.00000000,0.69908935,0.71503432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[14.780,238.559,-5.000],[0.00000000,0.70652027,0.70769280,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[14.089,239.933,-5.000],[0.00000000,0.71387410,0.70027407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[14.062,239.987,-5.000],[0.00000000,0.71387410,0.70027407,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[13.343,241.414,-5.000],[0.00000000,0.72067045,0.69327780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[12.842,242.516,-5.000],[0.00000000,0.72577040,0.68793701,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[12.681,242.869,-4.757],[0.00000000,0.72739823,0.68621557,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[12.655,242.926,-4.718],[0.00000000,0.72739823,0.68621557,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[11.967,244.437,-3.681],[0.00000000,0.73361367,0.67956676,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[11.334,245.973,-2.643],[0.00000000,0.73976834,0.67286165,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[11.117,246.500,-2.286],[0.00000000,0.73976834,0.67286165,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[10.653,247.627,-1.524],[0.00000000,0.74306282,0.66922167,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[10.210,248.764,-0.762],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,0.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,5.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,6.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,15.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_604()
    MoveL [[17.249,200.545,6.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.249,200.545,5.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.249,200.545,0.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.238,196.708,-2.701],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[19.940,195.356,-3.653],[0.00000000,0.70712327,0.70709029,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[20.660,194.014,-4.605],[0.00000000,0.70464834,0.70955671,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[20.958,193.457,-5.000],[0.00000000,0.70266317,0.71152264,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[21.380,192.672,-5.000],[0.00000000,0.69985486,0.71428508,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[22.136,191.350,-5.000],[0.00000000,0.69502965,0.71898108,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[22.156,191.314,-5.000],[0.00000000,0.69502965,0.71898108,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[22.932,189.956,-5.000],[0.00000000,0.68816910,0.72555034,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[23.759,188.629,-5.000],[0.00000000,0.68124646,0.73205413,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[24.654,187.194,-5.000],[0.00000000,0.68124646,0.73205413,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[26.375,184.432,-5.000],[0.00000000,0.67269916,0.73991610,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.223,181.753,-5.000],[0.00000000,0.66406114,0.74767828,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[28.322,181.609,-5.000],[0.00000000,0.66406114,0.74767828,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[30.270,178.786,-5.000],[0.00000000,0.65615492,0.75462621,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.334,176.047,-5.000],[0.00000000,0.64817601,0.76149055,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[32.858,175.352,-5.000],[0.00000000,0.64817601,0.76149055,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[33.320,174.739,-5.000],[0.00000000,0.64719773,0.76232217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.617,173.019,-3.653],[0.00000000,0.64444554,0.76465021,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.421,170.720,-1.827],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,0.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,5.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,6.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,15.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_605()
    MoveL [[12.019,197.833,6.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.019,197.833,5.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.019,197.833,0.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.972,194.068,-2.650],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[14.710,192.644,-3.653],[0.00000000,0.70712483,0.70708873,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[15.469,191.230,-4.656],[0.00000000,0.70465147,0.70955360,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[15.729,190.745,-5.000],[0.00000000,0.70300969,0.71118027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[16.227,189.817,-5.000],[0.00000000,0.69985783,0.71428217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[17.024,188.424,-5.000],[0.00000000,0.69503247,0.71897835,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.042,188.392,-5.000],[0.00000000,0.69503247,0.71897835,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.857,186.967,-5.000],[0.00000000,0.68817526,0.72554450,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[18.725,185.574,-5.000],[0.00000000,0.68125602,0.73204525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[19.654,184.083,-5.000],[0.00000000,0.68125602,0.73204525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[21.451,181.199,-5.000],[0.00000000,0.67270774,0.73990830,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.381,178.401,-5.000],[0.00000000,0.66406872,0.74767154,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[23.473,178.268,-5.000],[0.00000000,0.66406872,0.74767154,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[25.494,175.337,-5.000],[0.00000000,0.65616170,0.75462032,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.637,172.495,-5.000],[0.00000000,0.64818198,0.76148547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[28.224,171.715,-5.000],[0.00000000,0.64818198,0.76148547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[28.686,171.102,-5.000],[0.00000000,0.64720292,0.76231776,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[29.983,169.381,-3.653],[0.00000000,0.64444854,0.76464768,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.788,167.083,-1.827],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,0.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,5.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,6.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,15.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_606()
    MoveL [[87.182,183.930,6.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.182,183.930,5.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.182,183.930,0.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.633,181.043,-1.827],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.085,178.155,-3.653],[0.00000000,0.81408246,0.58074929,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.413,176.025,-5.000],[0.00000000,0.81433029,0.58040174,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[88.530,175.267,-5.000],[0.00000000,0.81441853,0.58027792,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[88.708,174.112,-5.000],[0.00000000,0.81441853,0.58027792,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[89.260,170.524,-5.000],[0.00000000,0.81515395,0.57924437,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.795,166.932,-5.000],[0.00000000,0.81588806,0.57820989,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[89.829,166.705,-5.000],[0.00000000,0.81588806,0.57820989,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[90.329,163.341,-5.000],[0.00000000,0.81672052,0.57703344,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.811,159.974,-5.000],[0.00000000,0.81755129,0.57585578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[90.878,159.501,-5.000],[0.00000000,0.81755129,0.57585578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[90.987,158.741,-5.000],[0.00000000,0.81767176,0.57568471,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[91.292,156.608,-3.653],[0.00000000,0.81800979,0.57520429,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.696,153.713,-1.827],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,0.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,5.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,6.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,15.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_607()
    MoveL [[81.362,183.020,6.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.362,183.020,5.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.362,183.020,0.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.813,180.132,-1.827],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.265,177.245,-3.653],[0.00000000,0.81408243,0.58074935,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.593,175.115,-5.000],[0.00000000,0.81433022,0.58040183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[82.710,174.356,-5.000],[0.00000000,0.81441845,0.58027803,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[82.886,173.214,-5.000],[0.00000000,0.81441845,0.58027803,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[83.436,169.641,-5.000],[0.00000000,0.81515385,0.57924450,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.968,166.066,-5.000],[0.00000000,0.81588795,0.57821005,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[84.003,165.836,-5.000],[0.00000000,0.81588795,0.57821005,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[84.501,162.490,-5.000],[0.00000000,0.81672039,0.57703363,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.979,159.141,-5.000],[0.00000000,0.81755113,0.57585601,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[85.044,158.686,-5.000],[0.00000000,0.81755113,0.57585601,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[85.153,157.926,-5.000],[0.00000000,0.81767162,0.57568491,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[85.458,155.792,-3.653],[0.00000000,0.81800971,0.57520441,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.862,152.898,-1.827],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,0.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,5.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,6.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,15.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_608()
    MoveL [[144.667,66.522,6.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.667,66.522,5.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.667,66.522,0.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[147.402,67.552,-1.827],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.137,68.581,-3.653],[0.00000000,0.99780596,-0.06620618,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.164,69.312,-5.000],[0.00000000,0.99762830,-0.06883154,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.887,69.572,-5.000],[0.00000000,0.99756334,-0.06976656,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.792,70.259,-5.000],[0.00000000,0.99756334,-0.06976656,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.890,71.735,-5.000],[0.00000000,0.99698178,-0.07763594,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.033,73.082,-5.000],[0.00000000,0.99633813,-0.08550048,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[163.309,73.171,-5.000],[0.00000000,0.99633813,-0.08550048,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[167.176,74.428,-5.000],[0.00000000,0.99552143,-0.09453615,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.086,75.544,-5.000],[0.00000000,0.99462279,-0.10356403,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[171.357,75.622,-5.000],[0.00000000,0.99462279,-0.10356403,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[174.996,76.660,-5.000],[0.00000000,0.99347931,-0.11401256,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.675,77.545,-5.000],[0.00000000,0.99222607,-0.12444850,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[179.513,77.746,-5.000],[0.00000000,0.99222607,-0.12444850,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[180.259,77.925,-5.000],[0.00000000,0.99203242,-0.12598283,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[182.354,78.429,-3.653],[0.00000000,0.99147609,-0.13028879,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.211,79.045,-1.827],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,0.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,5.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,6.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,15.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_609()
    MoveL [[146.743,61.009,6.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.743,61.009,5.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.743,61.009,0.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[149.478,62.039,-1.827],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.213,63.069,-3.653],[0.00000000,0.99780612,-0.06620389,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.240,63.799,-5.000],[0.00000000,0.99762857,-0.06882756,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.962,64.059,-5.000],[0.00000000,0.99756367,-0.06976197,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[156.798,64.721,-5.000],[0.00000000,0.99756367,-0.06976197,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[160.803,66.164,-5.000],[0.00000000,0.99698222,-0.07763025,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.850,67.479,-5.000],[0.00000000,0.99633871,-0.08549369,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[165.141,67.574,-5.000],[0.00000000,0.99633871,-0.08549369,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[168.898,68.795,-5.000],[0.00000000,0.99552224,-0.09452764,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.698,69.880,-5.000],[0.00000000,0.99462385,-0.10355381,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[172.987,69.962,-5.000],[0.00000000,0.99462385,-0.10355381,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[176.497,70.964,-5.000],[0.00000000,0.99348079,-0.11399961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.047,71.817,-5.000],[0.00000000,0.99222803,-0.12443283,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[180.754,71.988,-5.000],[0.00000000,0.99222803,-0.12443283,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[181.501,72.167,-5.000],[0.00000000,0.99203415,-0.12596922,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.596,72.671,-3.653],[0.00000000,0.99147712,-0.13028096,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.453,73.287,-1.827],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,0.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,5.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,6.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,15.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_610()
    MoveL [[197.406,153.711,6.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.406,153.711,5.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.406,153.711,0.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.367,157.457,-2.341],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.345,159.556,-3.653],[0.00000000,0.85373386,0.52070961,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.325,161.654,-4.965],[0.00000000,0.85382380,0.52056211,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[197.324,161.710,-5.000],[0.00000000,0.85382773,0.52055567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[197.304,163.753,-5.000],[0.00000000,0.85397025,0.52032183,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.286,165.851,-5.000],[0.00000000,0.85411664,0.52008150,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.284,166.148,-5.000],[0.00000000,0.85411664,0.52008150,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.263,168.544,-5.000],[0.00000000,0.85423075,0.51989405,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.245,170.939,-5.000],[0.00000000,0.85434482,0.51970658,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.243,171.236,-5.000],[0.00000000,0.85434482,0.51970658,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.222,173.928,-5.000],[0.00000000,0.85443624,0.51955626,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.203,176.621,-5.000],[0.00000000,0.85452763,0.51940593,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.201,176.917,-5.000],[0.00000000,0.85452763,0.51940593,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.180,179.906,-5.000],[0.00000000,0.85460252,0.51928271,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.161,182.895,-5.000],[0.00000000,0.85467738,0.51915948,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.159,183.192,-5.000],[0.00000000,0.85467738,0.51915948,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.138,186.477,-5.000],[0.00000000,0.85473985,0.51905664,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.118,189.763,-5.000],[0.00000000,0.85480230,0.51895378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[197.113,190.719,-5.000],[0.00000000,0.85480230,0.51895378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.108,191.487,-5.000],[0.00000000,0.85480952,0.51894189,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.095,193.642,-3.653],[0.00000000,0.85482980,0.51890848,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.079,196.564,-1.827],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,0.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,5.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,6.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,15.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_611()
    MoveL [[191.516,153.650,6.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.516,153.650,5.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.516,153.650,0.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.477,157.392,-2.339],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.455,159.494,-3.653],[0.00000000,0.85373385,0.52070963,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.434,161.597,-4.967],[0.00000000,0.85382378,0.52056215,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[191.434,161.649,-5.000],[0.00000000,0.85382744,0.52055615,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[191.414,163.699,-5.000],[0.00000000,0.85397024,0.52032185,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.396,165.802,-5.000],[0.00000000,0.85411663,0.52008152,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.393,166.098,-5.000],[0.00000000,0.85411663,0.52008152,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.373,168.496,-5.000],[0.00000000,0.85423074,0.51989407,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.354,170.894,-5.000],[0.00000000,0.85434481,0.51970659,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.352,171.191,-5.000],[0.00000000,0.85434481,0.51970659,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.331,173.885,-5.000],[0.00000000,0.85443624,0.51955627,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.312,176.580,-5.000],[0.00000000,0.85452763,0.51940594,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.310,176.876,-5.000],[0.00000000,0.85452763,0.51940594,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.289,179.867,-5.000],[0.00000000,0.85460252,0.51928272,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.270,182.858,-5.000],[0.00000000,0.85467738,0.51915948,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.268,183.154,-5.000],[0.00000000,0.85467738,0.51915948,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.247,186.441,-5.000],[0.00000000,0.85473985,0.51905664,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.228,189.728,-5.000],[0.00000000,0.85480230,0.51895378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[191.222,190.686,-5.000],[0.00000000,0.85480230,0.51895378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.218,191.453,-5.000],[0.00000000,0.85480952,0.51894189,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.205,193.608,-3.653],[0.00000000,0.85482980,0.51890848,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.188,196.531,-1.827],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,0.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,5.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,6.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,15.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_612()
    MoveL [[199.903,190.753,6.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.903,190.753,5.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.903,190.753,0.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.981,190.711,-1.827],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.058,190.670,-3.653],[0.00000000,0.23297714,0.97248221,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.904,190.635,-5.000],[0.00000000,0.23259546,0.97257357,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.136,190.622,-5.000],[0.00000000,0.23245951,0.97260608,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[189.167,190.590,-5.000],[0.00000000,0.23245951,0.97260608,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[184.762,190.519,-5.000],[0.00000000,0.23133782,0.97287348,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.357,190.427,-5.000],[0.00000000,0.23021583,0.97313960,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[180.114,190.422,-5.000],[0.00000000,0.23021583,0.97313960,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[175.953,190.335,-5.000],[0.00000000,0.22896159,0.97343546,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.792,190.226,-5.000],[0.00000000,0.22770698,0.97372970,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[171.549,190.220,-5.000],[0.00000000,0.22770698,0.97372970,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[167.631,190.118,-5.000],[0.00000000,0.22629532,0.97405874,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.714,189.993,-5.000],[0.00000000,0.22488318,0.97438573,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.718,189.962,-5.000],[0.00000000,0.22488318,0.97438573,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[161.951,189.937,-5.000],[0.00000000,0.22467980,0.97443265,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[159.797,189.869,-3.653],[0.00000000,0.22410878,0.97456414,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.876,189.766,-1.827],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,0.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,5.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,6.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,15.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_613()
    MoveL [[199.986,184.863,6.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.986,184.863,5.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.986,184.863,0.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.064,184.821,-1.827],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.142,184.780,-3.653],[0.00000000,0.23297718,0.97248220,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.987,184.745,-5.000],[0.00000000,0.23259553,0.97257355,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.220,184.732,-5.000],[0.00000000,0.23245958,0.97260606,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[189.261,184.701,-5.000],[0.00000000,0.23245958,0.97260606,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[184.871,184.629,-5.000],[0.00000000,0.23133791,0.97287346,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.481,184.537,-5.000],[0.00000000,0.23021594,0.97313957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[180.236,184.532,-5.000],[0.00000000,0.23021594,0.97313957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[176.091,184.446,-5.000],[0.00000000,0.22896172,0.97343543,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.946,184.338,-5.000],[0.00000000,0.22770713,0.97372967,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[171.701,184.331,-5.000],[0.00000000,0.22770713,0.97372967,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[167.801,184.230,-5.000],[0.00000000,0.22629550,0.97405870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.902,184.106,-5.000],[0.00000000,0.22488340,0.97438568,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[162.924,184.074,-5.000],[0.00000000,0.22488340,0.97438568,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[162.157,184.050,-5.000],[0.00000000,0.22467999,0.97443260,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.003,183.981,-3.653],[0.00000000,0.22410889,0.97456411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.082,183.879,-1.827],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,0.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,5.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,6.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,15.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_614()
    MoveL [[135.103,233.598,6.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.103,233.598,5.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.103,233.598,0.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.343,234.558,-1.827],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.582,235.518,-3.653],[0.00000000,0.39921166,0.91685880,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.549,236.231,-5.000],[0.00000000,0.39957313,0.91670132,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[126.824,236.484,-5.000],[0.00000000,0.39970187,0.91664519,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[125.830,236.832,-5.000],[0.00000000,0.39970187,0.91664519,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[122.709,237.926,-5.000],[0.00000000,0.40083143,0.91615182,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.593,239.034,-5.000],[0.00000000,0.40196037,0.91565706,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[119.279,239.146,-5.000],[0.00000000,0.40196037,0.91565706,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[116.477,240.143,-5.000],[0.00000000,0.40334418,0.91504834,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.682,241.156,-5.000],[0.00000000,0.40472707,0.91443753,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[113.369,241.270,-5.000],[0.00000000,0.40472707,0.91443753,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[110.886,242.170,-5.000],[0.00000000,0.40646174,0.91366780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.411,243.089,-5.000],[0.00000000,0.40819495,0.91289478,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[108.100,243.205,-5.000],[0.00000000,0.40819495,0.91289478,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[105.935,244.008,-5.000],[0.00000000,0.41043305,0.91189073,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.778,244.833,-5.000],[0.00000000,0.41266868,0.91088120,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[103.471,244.951,-5.000],[0.00000000,0.41266868,0.91088120,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[101.620,245.658,-5.000],[0.00000000,0.41566606,0.90951730,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[99.941,246.326,-5.000],[0.00000000,0.41839631,0.90826457,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[99.780,246.390,-4.891],[0.00000000,0.41865894,0.90814354,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[97.939,247.122,-3.653],[0.00000000,0.42057019,0.90726001,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.104,247.870,-2.415],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,0.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,5.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,6.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,15.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_615()
    MoveL [[137.038,239.161,6.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.038,239.161,5.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.038,239.161,0.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.278,240.122,-1.827],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.518,241.082,-3.653],[0.00000000,0.39921157,0.91685883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.484,241.794,-5.000],[0.00000000,0.39957299,0.91670139,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[128.759,242.048,-5.000],[0.00000000,0.39970170,0.91664527,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[127.775,242.393,-5.000],[0.00000000,0.39970170,0.91664527,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[124.669,243.481,-5.000],[0.00000000,0.40083119,0.91615193,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.569,244.584,-5.000],[0.00000000,0.40196007,0.91565720,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[121.251,244.697,-5.000],[0.00000000,0.40196007,0.91565720,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[118.468,245.687,-5.000],[0.00000000,0.40334374,0.91504854,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.691,246.694,-5.000],[0.00000000,0.40472649,0.91443779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[115.373,246.809,-5.000],[0.00000000,0.40472649,0.91443779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[114.288,247.203,-5.000],[0.00000000,0.40549205,0.91409857,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[112.914,247.701,-4.087],[0.00000000,0.40646085,0.91366820,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[110.462,248.611,-2.452],[0.00000000,0.40819375,0.91289532,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.623,249.294,-1.226],[0.00000000,0.40819375,0.91289532,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[108.010,249.521,-0.817],[0.00000000,0.39406795,0.91908131,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[107.384,249.711,-0.409],[0.00000000,0.37984844,0.92504874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[106.759,249.900,0.000],[0.00000000,0.37984844,0.92504874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[106.759,249.900,5.000],[0.00000000,0.37984844,0.92504874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.759,249.900,6.000],[0.00000000,0.37984844,0.92504874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.759,249.900,15.000],[0.00000000,0.37984844,0.92504874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_616()
    MoveL [[111.018,249.900,6.000],[0.00000000,0.84882408,0.52867541,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.018,249.900,5.000],[0.00000000,0.84882408,0.52867541,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.018,249.900,0.000],[0.00000000,0.84882408,0.52867541,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.044,249.015,-0.553],[0.00000000,0.84882408,0.52867541,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[111.069,248.130,-1.107],[0.00000000,0.84910431,0.52822521,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[111.093,247.245,-1.660],[0.00000000,0.84938430,0.52777486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[111.124,246.069,-2.395],[0.00000000,0.84938430,0.52777486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[111.179,244.008,-3.684],[0.00000000,0.84951115,0.52757066,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.232,241.947,-4.972],[0.00000000,0.84963795,0.52736643,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[111.233,241.903,-5.000],[0.00000000,0.84963795,0.52736643,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[111.239,241.674,-5.000],[0.00000000,0.84963795,0.52736643,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[111.299,239.339,-5.000],[0.00000000,0.84973806,0.52720510,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.357,237.004,-5.000],[0.00000000,0.84983814,0.52704376,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[111.364,236.731,-5.000],[0.00000000,0.84983814,0.52704376,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[111.429,234.122,-5.000],[0.00000000,0.84991917,0.52691310,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.493,231.514,-5.000],[0.00000000,0.85000017,0.52678242,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[111.499,231.240,-5.000],[0.00000000,0.85000017,0.52678242,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[111.569,228.357,-5.000],[0.00000000,0.85006708,0.52667443,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.638,225.475,-5.000],[0.00000000,0.85013398,0.52656643,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[111.650,224.966,-5.000],[0.00000000,0.85013398,0.52656643,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[111.668,224.199,-5.000],[0.00000000,0.85014167,0.52655402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[111.720,222.044,-3.653],[0.00000000,0.85016325,0.52651917,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.788,219.123,-1.827],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,0.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,5.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,6.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,15.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_617()
    MoveL [[105.125,249.900,6.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.125,249.900,5.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.125,249.900,0.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.153,248.935,-0.603],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[105.181,247.970,-1.207],[0.00000000,0.84912119,0.52819808,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[105.206,247.005,-1.810],[0.00000000,0.84938432,0.52777484,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[105.236,245.912,-2.493],[0.00000000,0.84938432,0.52777484,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[105.290,243.854,-3.780],[0.00000000,0.84951117,0.52757064,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.341,241.903,-5.000],[0.00000000,0.84963142,0.52737695,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[105.343,241.797,-5.000],[0.00000000,0.84963796,0.52736641,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[105.350,241.522,-5.000],[0.00000000,0.84963796,0.52736641,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[105.410,239.190,-5.000],[0.00000000,0.84973807,0.52720509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.468,236.858,-5.000],[0.00000000,0.84983815,0.52704376,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[105.475,236.584,-5.000],[0.00000000,0.84983815,0.52704376,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[105.540,233.977,-5.000],[0.00000000,0.84991917,0.52691309,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.604,231.371,-5.000],[0.00000000,0.85000017,0.52678242,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[105.610,231.096,-5.000],[0.00000000,0.85000017,0.52678242,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[105.680,228.216,-5.000],[0.00000000,0.85006708,0.52667443,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.749,225.335,-5.000],[0.00000000,0.85013399,0.52656643,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[105.761,224.827,-5.000],[0.00000000,0.85013399,0.52656643,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[105.779,224.060,-5.000],[0.00000000,0.85014167,0.52655402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[105.830,221.906,-3.653],[0.00000000,0.85016326,0.52651917,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.899,218.984,-1.827],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,0.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,5.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,6.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,15.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_618()
    MoveL [[115.793,242.670,6.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.793,242.670,5.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.793,242.670,0.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.858,241.398,-2.585],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.231,240.872,-3.653],[0.00000000,0.99662863,-0.08204500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.613,240.319,-4.722],[0.00000000,0.99697215,-0.07775939,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[108.582,240.308,-4.742],[0.00000000,0.99697215,-0.07775939,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[108.192,240.175,-5.000],[0.00000000,0.99713875,-0.07559311,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[106.996,239.765,-5.000],[0.00000000,0.99762046,-0.06894500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[105.429,239.166,-5.000],[0.00000000,0.99819084,-0.06012523,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[105.401,239.155,-5.000],[0.00000000,0.99819084,-0.06012523,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[103.863,238.567,-5.000],[0.00000000,0.99869918,-0.05098970,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[102.348,237.924,-5.000],[0.00000000,0.99912391,-0.04184990,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[102.322,237.913,-5.000],[0.00000000,0.99912391,-0.04184990,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[100.833,237.280,-5.000],[0.00000000,0.99947484,-0.03240431,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[99.368,236.591,-5.000],[0.00000000,0.99973648,-0.02295583,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[99.345,236.580,-5.000],[0.00000000,0.99973648,-0.02295583,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[97.904,235.903,-5.000],[0.00000000,0.99991267,-0.01321597,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[96.491,235.170,-5.000],[0.00000000,0.99999396,-0.00347485,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[96.470,235.159,-5.000],[0.00000000,0.99999396,-0.00347485,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[95.077,234.436,-5.000],[0.00000000,0.99997862,0.00653855,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[93.714,233.658,-5.000],[0.00000000,0.99986302,0.01655129,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[93.697,233.648,-5.000],[0.00000000,0.99986302,0.01655129,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[92.351,232.881,-5.000],[0.00000000,0.99964048,0.02681239,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[91.038,232.058,-5.000],[0.00000000,0.99931265,0.03707066,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[91.024,232.049,-5.000],[0.00000000,0.99931265,0.03707066,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[89.726,231.236,-5.000],[0.00000000,0.99886893,0.04754856,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[88.463,230.369,-5.000],[0.00000000,0.99831535,0.05802122,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[88.451,230.361,-5.000],[0.00000000,0.99831535,0.05802122,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[87.200,229.502,-5.000],[0.00000000,0.99763873,0.06868022,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[85.986,228.590,-5.000],[0.00000000,0.99684830,0.07933139,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.977,228.583,-5.000],[0.00000000,0.99684830,0.07933139,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[84.773,227.678,-5.000],[0.00000000,0.99592988,0.09013147,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[84.109,227.133,-5.000],[0.00000000,0.99535417,0.09628128,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[83.608,226.722,-4.595],[0.00000000,0.99489445,0.10092096,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[82.444,225.765,-3.653],[0.00000000,0.99432776,0.10635934,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[81.301,224.784,-2.711],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,0.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,5.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,6.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,15.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_619()
    MoveL [[113.981,248.275,6.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.981,248.275,5.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.981,248.275,0.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[110.143,247.035,-2.521],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.419,246.478,-3.653],[0.00000000,0.99662881,-0.08204270,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.705,245.891,-4.786],[0.00000000,0.99697251,-0.07775480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[106.677,245.881,-4.804],[0.00000000,0.99697251,-0.07775480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[106.380,245.780,-5.000],[0.00000000,0.99709221,-0.07620444,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[104.990,245.304,-5.000],[0.00000000,0.99762079,-0.06894032,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[103.325,244.667,-5.000],[0.00000000,0.99819113,-0.06012046,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[103.300,244.658,-5.000],[0.00000000,0.99819113,-0.06012046,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[101.660,244.031,-5.000],[0.00000000,0.99869943,-0.05098487,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[100.044,243.344,-5.000],[0.00000000,0.99912411,-0.04184502,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[100.021,243.334,-5.000],[0.00000000,0.99912411,-0.04184502,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[98.428,242.657,-5.000],[0.00000000,0.99947500,-0.03239943,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[96.861,241.921,-5.000],[0.00000000,0.99973659,-0.02295094,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[96.841,241.911,-5.000],[0.00000000,0.99973659,-0.02295094,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[95.295,241.184,-5.000],[0.00000000,0.99991273,-0.01321112,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[93.778,240.397,-5.000],[0.00000000,0.99999398,-0.00347005,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[93.760,240.388,-5.000],[0.00000000,0.99999398,-0.00347005,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[92.261,239.610,-5.000],[0.00000000,0.99997859,0.00654325,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[90.795,238.773,-5.000],[0.00000000,0.99986294,0.01655589,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[90.779,238.765,-5.000],[0.00000000,0.99986294,0.01655589,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[89.328,237.936,-5.000],[0.00000000,0.99964036,0.02681681,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[87.911,237.049,-5.000],[0.00000000,0.99931249,0.03707492,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[87.899,237.041,-5.000],[0.00000000,0.99931249,0.03707492,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[86.495,236.161,-5.000],[0.00000000,0.99886874,0.04755258,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[85.129,235.224,-5.000],[0.00000000,0.99831513,0.05802501,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.119,235.217,-5.000],[0.00000000,0.99831513,0.05802501,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[83.763,234.286,-5.000],[0.00000000,0.99763849,0.06868370,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[82.448,233.298,-5.000],[0.00000000,0.99684805,0.07933457,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[82.441,233.293,-5.000],[0.00000000,0.99684805,0.07933457,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[81.133,232.310,-5.000],[0.00000000,0.99592962,0.09013429,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[80.271,231.602,-5.000],[0.00000000,0.99523593,0.09749583,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[79.870,231.272,-4.675],[0.00000000,0.99489420,0.10092342,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[78.606,230.235,-3.653],[0.00000000,0.99432763,0.10636057,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[77.366,229.169,-2.631],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,0.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,5.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,6.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,15.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_620()
    MoveL [[79.568,234.692,6.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.568,234.692,5.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.568,234.692,0.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.314,230.779,-2.451],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.189,228.859,-3.653],[0.00000000,0.87209819,0.48933092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.073,226.939,-4.856],[0.00000000,0.87156709,0.49027626,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[79.059,226.708,-5.000],[0.00000000,0.87146712,0.49045394,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[78.957,225.018,-5.000],[0.00000000,0.87073370,0.49175484,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[78.853,223.097,-5.000],[0.00000000,0.86989780,0.49323201,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[78.835,222.768,-5.000],[0.00000000,0.86989780,0.49323201,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[78.714,220.517,-5.000],[0.00000000,0.86927139,0.49433517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.605,218.265,-5.000],[0.00000000,0.86864357,0.49543753,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[78.589,217.936,-5.000],[0.00000000,0.86864357,0.49543753,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[78.463,215.356,-5.000],[0.00000000,0.86815562,0.49629207,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.348,212.775,-5.000],[0.00000000,0.86766683,0.49714613,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[78.333,212.447,-5.000],[0.00000000,0.86766683,0.49714613,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[78.203,209.538,-5.000],[0.00000000,0.86727604,0.49782756,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.082,206.628,-5.000],[0.00000000,0.86688471,0.49850868,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[78.068,206.300,-5.000],[0.00000000,0.86688471,0.49850868,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[77.934,203.063,-5.000],[0.00000000,0.86656470,0.49906475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.807,199.825,-5.000],[0.00000000,0.86624433,0.49962062,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[77.795,199.497,-5.000],[0.00000000,0.86624433,0.49962062,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[77.656,195.931,-5.000],[0.00000000,0.86597747,0.50008301,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.524,192.365,-5.000],[0.00000000,0.86571037,0.50054525,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[77.476,191.065,-5.000],[0.00000000,0.86571037,0.50054525,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[77.448,190.298,-5.000],[0.00000000,0.86567952,0.50059861,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[77.368,188.144,-3.653],[0.00000000,0.86559289,0.50074839,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.263,185.224,-1.827],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,0.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,5.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,6.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,15.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_621()
    MoveL [[73.690,235.074,6.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.690,235.074,5.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.690,235.074,0.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.437,231.184,-2.436],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.311,229.241,-3.653],[0.00000000,0.87209869,0.48933002,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.193,227.297,-4.870],[0.00000000,0.87156810,0.49027447,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[73.181,227.090,-5.000],[0.00000000,0.87147937,0.49043217,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[73.075,225.353,-5.000],[0.00000000,0.87073440,0.49175360,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[72.971,223.409,-5.000],[0.00000000,0.86989820,0.49323131,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.953,223.085,-5.000],[0.00000000,0.86989820,0.49323131,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.831,220.817,-5.000],[0.00000000,0.86927167,0.49433466,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.721,218.548,-5.000],[0.00000000,0.86864375,0.49543722,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.705,218.224,-5.000],[0.00000000,0.86864375,0.49543722,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.579,215.630,-5.000],[0.00000000,0.86815575,0.49629184,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.463,213.036,-5.000],[0.00000000,0.86766692,0.49714598,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.448,212.711,-5.000],[0.00000000,0.86766692,0.49714598,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.318,209.791,-5.000],[0.00000000,0.86727610,0.49782744,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.196,206.871,-5.000],[0.00000000,0.86688475,0.49850860,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.183,206.545,-5.000],[0.00000000,0.86688475,0.49850860,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[72.048,203.300,-5.000],[0.00000000,0.86656473,0.49906469,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.921,200.053,-5.000],[0.00000000,0.86624435,0.49962058,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[71.908,199.727,-5.000],[0.00000000,0.86624435,0.49962058,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[71.769,196.155,-5.000],[0.00000000,0.86597750,0.50008297,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.637,192.582,-5.000],[0.00000000,0.86571039,0.50054522,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[71.589,191.276,-5.000],[0.00000000,0.86571039,0.50054522,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[71.561,190.509,-5.000],[0.00000000,0.86567954,0.50059858,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[71.482,188.356,-3.653],[0.00000000,0.86559290,0.50074838,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.377,185.435,-1.827],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,0.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,5.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,6.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,15.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_622()
    MoveL [[37.264,183.720,6.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.264,183.720,5.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.264,183.720,0.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.170,180.941,-1.827],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.075,178.163,-3.653],[0.00000000,0.76386083,0.64538099,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.754,176.117,-5.000],[0.00000000,0.76322195,0.64613641,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[39.996,175.389,-5.000],[0.00000000,0.76299420,0.64640533,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[40.328,174.389,-5.000],[0.00000000,0.76299420,0.64640533,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[41.383,171.207,-5.000],[0.00000000,0.76101698,0.64873196,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.478,168.039,-5.000],[0.00000000,0.75903266,0.65105255,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[42.580,167.744,-5.000],[0.00000000,0.75903266,0.65105255,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[43.572,164.871,-5.000],[0.00000000,0.75663881,0.65383310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.607,162.014,-5.000],[0.00000000,0.75423477,0.65660484,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[44.713,161.719,-5.000],[0.00000000,0.75423477,0.65660484,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[45.641,159.156,-5.000],[0.00000000,0.75127922,0.65998449,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.615,156.610,-5.000],[0.00000000,0.74830854,0.66335084,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[46.727,156.316,-5.000],[0.00000000,0.74830854,0.66335084,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[47.588,154.064,-5.000],[0.00000000,0.74457145,0.66754278,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.500,151.832,-5.000],[0.00000000,0.74081088,0.67171366,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[48.597,151.595,-5.000],[0.00000000,0.74057011,0.67197910,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[49.411,149.600,-3.653],[0.00000000,0.73854047,0.67420915,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.353,147.381,-2.146],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,0.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,5.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,6.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,15.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_623()
    MoveL [[31.663,181.895,6.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.663,181.895,5.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.663,181.895,0.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.569,179.116,-1.827],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.475,176.337,-3.653],[0.00000000,0.76386049,0.64538140,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.153,174.292,-5.000],[0.00000000,0.76322135,0.64613711,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.395,173.564,-5.000],[0.00000000,0.76299352,0.64640614,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.735,172.538,-5.000],[0.00000000,0.76299352,0.64640614,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[35.804,169.319,-5.000],[0.00000000,0.76101605,0.64873305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.911,166.114,-5.000],[0.00000000,0.75903150,0.65105391,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[37.010,165.826,-5.000],[0.00000000,0.75903150,0.65105391,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[38.018,162.909,-5.000],[0.00000000,0.75663719,0.65383497,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.069,160.006,-5.000],[0.00000000,0.75423268,0.65660723,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[39.172,159.722,-5.000],[0.00000000,0.75423268,0.65660723,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[40.119,157.104,-5.000],[0.00000000,0.75127620,0.65998793,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.114,154.503,-5.000],[0.00000000,0.74830457,0.66335531,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[41.221,154.224,-5.000],[0.00000000,0.74830457,0.66335531,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[42.109,151.902,-5.000],[0.00000000,0.74456541,0.66754951,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.049,149.601,-5.000],[0.00000000,0.74080274,0.67172263,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[43.174,149.295,-5.000],[0.00000000,0.74050158,0.67205462,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[43.989,147.300,-3.653],[0.00000000,0.73853639,0.67421362,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.959,145.011,-2.100],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,0.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,5.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,6.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,15.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_624()
    MoveL [[45.263,138.213,6.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.263,138.213,5.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.263,138.213,0.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.443,141.019,-1.827],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.623,143.824,-3.653],[0.00000000,0.77445276,0.63263175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.017,145.892,-5.000],[0.00000000,0.77439507,0.63270236,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.802,146.629,-5.000],[0.00000000,0.77437452,0.63272751,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.050,149.196,-5.000],[0.00000000,0.77437452,0.63272751,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.585,154.200,-5.000],[0.00000000,0.77420938,0.63292957,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.114,159.203,-5.000],[0.00000000,0.77404418,0.63313159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[39.060,159.387,-5.000],[0.00000000,0.77404418,0.63313159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[37.644,164.206,-5.000],[0.00000000,0.77386632,0.63334897,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.222,169.023,-5.000],[0.00000000,0.77368840,0.63356630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.628,171.037,-5.000],[0.00000000,0.77368840,0.63356630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[35.411,171.773,-5.000],[0.00000000,0.77366367,0.63359650,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.801,173.840,-3.653],[0.00000000,0.77359423,0.63368128,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.972,176.642,-1.827],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,0.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,5.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,6.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,15.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_625()
    MoveL [[50.917,139.866,6.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.917,139.866,5.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.917,139.866,0.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.097,142.671,-1.827],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.277,145.476,-3.653],[0.00000000,0.77445276,0.63263175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.672,147.544,-5.000],[0.00000000,0.77439507,0.63270236,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.456,148.281,-5.000],[0.00000000,0.77437452,0.63272751,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.703,150.851,-5.000],[0.00000000,0.77437452,0.63272751,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.237,155.858,-5.000],[0.00000000,0.77420937,0.63292957,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.766,160.864,-5.000],[0.00000000,0.77404418,0.63313159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[44.712,161.048,-5.000],[0.00000000,0.77404418,0.63313159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[43.295,165.870,-5.000],[0.00000000,0.77386632,0.63334897,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.872,170.690,-5.000],[0.00000000,0.77368840,0.63356630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.277,172.707,-5.000],[0.00000000,0.77368840,0.63356630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.059,173.444,-5.000],[0.00000000,0.77366367,0.63359650,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[40.449,175.510,-3.653],[0.00000000,0.77359423,0.63368129,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.620,178.313,-1.827],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.791,181.115,0.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.791,181.115,5.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.791,181.115,6.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.791,181.115,15.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_626()
    MoveL [[130.250,176.307,6.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.250,176.307,5.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.250,176.307,0.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.307,173.423,-1.919],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.992,171.551,-3.166],[0.00000000,0.63931695,0.76894333,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.803,169.729,-4.412],[0.00000000,0.63174325,0.77517770,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[132.831,169.666,-4.455],[0.00000000,0.63193311,0.77502293,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[133.186,168.869,-5.000],[0.00000000,0.63169802,0.77521456,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[133.614,167.907,-5.000],[0.00000000,0.63141848,0.77544226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[134.450,166.172,-5.000],[0.00000000,0.63111206,0.77569167,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[134.479,166.111,-5.000],[0.00000000,0.63130713,0.77553292,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[135.285,164.438,-5.000],[0.00000000,0.63045643,0.77622464,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[136.145,162.791,-5.000],[0.00000000,0.62982154,0.77673987,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[136.175,162.732,-5.000],[0.00000000,0.63002201,0.77657728,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[137.004,161.144,-5.000],[0.00000000,0.62881573,0.77755436,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[137.886,159.585,-5.000],[0.00000000,0.62783298,0.77834809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[137.918,159.528,-5.000],[0.00000000,0.62803896,0.77818190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[138.769,158.026,-5.000],[0.00000000,0.62645747,0.77945561,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[139.673,156.555,-5.000],[0.00000000,0.62510729,0.78053884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[139.706,156.501,-5.000],[0.00000000,0.62531877,0.78036942,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[140.577,155.085,-5.000],[0.00000000,0.62334306,0.78194848,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[141.501,153.703,-5.000],[0.00000000,0.62160641,0.78332973,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[141.536,153.652,-5.000],[0.00000000,0.62182323,0.78315763,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[142.426,152.322,-5.000],[0.00000000,0.61943597,0.78504718,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[143.370,151.029,-5.000],[0.00000000,0.61729534,0.78673151,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[143.405,150.981,-5.000],[0.00000000,0.61751707,0.78655748,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[144.313,149.737,-5.000],[0.00000000,0.61470400,0.78875788,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[145.274,148.533,-5.000],[0.00000000,0.61214479,0.79074569,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[145.310,148.488,-5.000],[0.00000000,0.61237071,0.79057075,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[146.236,147.329,-5.000],[0.00000000,0.60912244,0.79307619,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[147.213,146.214,-5.000],[0.00000000,0.60613472,0.79536199,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[147.249,146.173,-5.000],[0.00000000,0.60636366,0.79518747,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[148.190,145.099,-5.000],[0.00000000,0.60267795,0.79798452,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[149.182,144.073,-5.000],[0.00000000,0.59925864,0.80055548,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[149.218,144.035,-5.000],[0.00000000,0.59948889,0.80038308,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[150.173,143.046,-5.000],[0.00000000,0.59537333,0.80344919,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[151.177,142.107,-5.000],[0.00000000,0.59152888,0.80628381,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[151.213,142.074,-5.000],[0.00000000,0.59175803,0.80611565,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[152.181,141.168,-5.000],[0.00000000,0.58723308,0.80941788,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[153.197,140.315,-5.000],[0.00000000,0.58298240,0.81248478,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[153.717,139.878,-5.000],[0.00000000,0.58637299,0.81004119,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[154.212,139.463,-5.000],[0.00000000,0.58117395,0.81377935,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[154.723,139.068,-5.000],[0.00000000,0.57605471,0.81741114,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[154.732,139.062,-5.000],[0.00000000,0.57611092,0.81737152,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[155.235,138.674,-5.000],[0.00000000,0.57363828,0.81910874,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[155.748,138.300,-5.000],[0.00000000,0.57123532,0.82078634,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[155.757,138.294,-5.000],[0.00000000,0.57129031,0.82074806,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[156.262,137.927,-5.000],[0.00000000,0.56874168,0.82251620,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[156.778,137.574,-5.000],[0.00000000,0.56626247,0.82422498,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[156.786,137.569,-5.000],[0.00000000,0.56631591,0.82418826,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[157.294,137.222,-5.000],[0.00000000,0.56370071,0.82597912,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[157.811,136.889,-5.000],[0.00000000,0.56115447,0.82771110,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[158.329,136.557,-5.000],[0.00000000,0.57979452,0.81476273,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[158.821,136.188,-5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[158.936,136.101,-5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[165.333,131.298,0.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.333,131.298,5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.333,131.298,6.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.333,131.298,15.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_627()
    MoveL [[125.849,176.271,6.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.849,176.271,5.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.849,176.271,0.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.395,172.049,-2.810],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.100,170.125,-4.091],[0.00000000,0.64966873,0.76021743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[128.619,168.766,-5.000],[0.00000000,0.65167729,0.75849635,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[128.831,168.210,-5.000],[0.00000000,0.65249931,0.75778932,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[128.853,168.152,-5.000],[0.00000000,0.65266221,0.75764902,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[129.561,166.296,-5.000],[0.00000000,0.65254796,0.75774742,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[130.322,164.459,-5.000],[0.00000000,0.65261465,0.75768999,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[130.345,164.404,-5.000],[0.00000000,0.65277915,0.75754827,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[131.083,162.623,-5.000],[0.00000000,0.65236133,0.75790810,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[131.874,160.866,-5.000],[0.00000000,0.65212862,0.75810835,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[131.898,160.813,-5.000],[0.00000000,0.65229441,0.75796570,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[132.665,159.108,-5.000],[0.00000000,0.65155617,0.75860040,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[133.485,157.430,-5.000],[0.00000000,0.65100687,0.75907184,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[133.510,157.379,-5.000],[0.00000000,0.65117355,0.75892886,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[134.306,155.751,-5.000],[0.00000000,0.65009784,0.75985051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[135.157,154.151,-5.000],[0.00000000,0.64921447,0.76060540,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[135.182,154.103,-5.000],[0.00000000,0.64938150,0.76046280,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[136.008,152.550,-5.000],[0.00000000,0.64795165,0.76168147,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[136.889,151.029,-5.000],[0.00000000,0.64671699,0.76273005,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[136.915,150.984,-5.000],[0.00000000,0.64688366,0.76258870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[137.769,149.507,-5.000],[0.00000000,0.64508422,0.76411148,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[138.680,148.065,-5.000],[0.00000000,0.64348212,0.76546114,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[138.707,148.023,-5.000],[0.00000000,0.64364754,0.76532206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[139.591,146.622,-5.000],[0.00000000,0.64146529,0.76715206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[140.532,145.257,-5.000],[0.00000000,0.63948172,0.76880630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[140.558,145.219,-5.000],[0.00000000,0.63964477,0.76867065,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[141.473,143.893,-5.000],[0.00000000,0.63707015,0.77080583,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[142.444,142.608,-5.000],[0.00000000,0.63469458,0.77276309,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[142.470,142.573,-5.000],[0.00000000,0.63485389,0.77263221,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[143.415,141.322,-5.000],[0.00000000,0.63188264,0.77506408,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[144.416,140.115,-5.000],[0.00000000,0.62910974,0.77731649,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[144.441,140.084,-5.000],[0.00000000,0.62926367,0.77719189,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[145.417,138.908,-5.000],[0.00000000,0.62589887,0.77990423,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[146.448,137.780,-5.000],[0.00000000,0.62273056,0.78243636,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[146.472,137.753,-5.000],[0.00000000,0.62287716,0.78231966,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[147.479,136.651,-5.000],[0.00000000,0.61913151,0.78528732,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[148.540,135.602,-5.000],[0.00000000,0.61557927,0.78807497,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[149.079,135.068,-5.000],[0.00000000,0.61883699,0.78551943,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[149.601,134.552,-5.000],[0.00000000,0.61426195,0.78910218,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[150.143,134.057,-5.000],[0.00000000,0.60973580,0.79260472,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[150.148,134.052,-5.000],[0.00000000,0.60976906,0.79257914,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[150.684,133.561,-5.000],[0.00000000,0.60767465,0.79418607,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[151.234,133.086,-5.000],[0.00000000,0.60562731,0.79574843,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[151.239,133.081,-5.000],[0.00000000,0.60565895,0.79572435,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[151.783,132.610,-5.000],[0.00000000,0.60348704,0.79737281,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[152.340,132.154,-5.000],[0.00000000,0.60136148,0.79897708,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[152.345,132.150,-5.000],[0.00000000,0.60139132,0.79895462,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[152.896,131.698,-5.000],[0.00000000,0.59914878,0.80063771,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[153.461,131.261,-5.000],[0.00000000,0.59695182,0.80227709,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[154.025,130.825,-5.000],[0.00000000,0.59754403,0.80183610,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[154.595,130.397,-5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[156.678,128.832,-5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,0.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,6.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,15.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
