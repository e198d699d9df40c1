MODULE Bristle_P006
  ! bristle painting program Bristle: module 7 of 8: part 6, strokes 544..659; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part006()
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
    ! stroke 628: source stroke 143, grey50
    IF nLastStroke < 628 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[122.466,173.456,15.000],[0.00000000,0.65222648,0.75802416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.4447,23.6754,34.6544,0.0000,31.6702,-9.0253],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_628;
      nLastStroke := 628;
    ENDIF
    ! stroke 629: source stroke 204, grey50
    IF nLastStroke < 629 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[173.331,73.404,15.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.4637,40.5664,7.5499,0.0000,41.8837,-68.5665],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_629;
      nLastStroke := 629;
    ENDIF
    ! stroke 630: source stroke 204, grey50
    IF nLastStroke < 630 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[172.021,79.147,15.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.3751,39.5507,9.2642,0.0000,41.1851,-68.6551],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_630;
      nLastStroke := 630;
    ENDIF
    ! stroke 631: source stroke 217, grey50
    IF nLastStroke < 631 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[204.189,81.645,15.000],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.7186,39.9506,8.5904,0.0000,41.4591,-3.7274],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_631;
      nLastStroke := 631;
    ENDIF
    ! stroke 632: source stroke 217, grey50
    IF nLastStroke < 632 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[208.549,85.607,15.000],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.3990,39.4232,9.4789,0.0000,41.0980,-3.0469],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_632;
      nLastStroke := 632;
    ENDIF
    ! stroke 633: source stroke 216, grey50
    IF nLastStroke < 633 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[12.4123,42.7384,3.8559,0.0000,43.4056,-54.6138],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_633;
      nLastStroke := 633;
    ENDIF
    ! stroke 634: source stroke 216, grey50
    IF nLastStroke < 634 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[219.426,74.578,15.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.5144,41.6993,5.6279,0.0000,42.6728,-54.5118],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_634;
      nLastStroke := 634;
    ENDIF
    ! stroke 635: source stroke 208, grey50
    IF nLastStroke < 635 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[224.420,162.773,15.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.4264,27.6898,28.5259,0.0000,33.7843,-40.9778],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_635;
      nLastStroke := 635;
    ENDIF
    ! stroke 636: source stroke 208, grey50
    IF nLastStroke < 636 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[223.929,156.903,15.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.0845,28.5735,27.1466,0.0000,34.2798,-41.3197],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_636;
      nLastStroke := 636;
    ENDIF
    ! stroke 637: source stroke 187, grey50
    IF nLastStroke < 637 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[201.160,198.859,15.000],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.1927,21.1091,38.4439,0.0000,30.4470,43.6301],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_637;
      nLastStroke := 637;
    ENDIF
    ! stroke 638: source stroke 187, grey50
    IF nLastStroke < 638 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[195.271,199.026,15.000],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.1420,20.8579,38.8091,0.0000,30.3330,42.5793],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_638;
      nLastStroke := 638;
    ENDIF
    ! stroke 639: source stroke 209, grey70
    IF nLastStroke < 639 THEN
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
      MoveAbsJ [[11.2991,29.7670,25.2679,0.0000,34.9651,20.7355],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_639;
      nLastStroke := 639;
    ENDIF
    ! stroke 640: source stroke 209, grey70
    IF nLastStroke < 640 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[190.823,140.724,15.000],[0.00000000,0.76287402,0.64654715,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.3820,29.8918,25.0704,0.0000,35.0378,19.8185],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_640;
      nLastStroke := 640;
    ENDIF
    ! stroke 641: source stroke 191, grey70
    IF nLastStroke < 641 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[191.876,189.783,15.000],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.1655,22.1939,36.8550,0.0000,30.9511,39.4370],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_641;
      nLastStroke := 641;
    ENDIF
    ! stroke 642: source stroke 191, grey70
    IF nLastStroke < 642 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[185.985,189.727,15.000],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.1200,22.0112,37.1240,0.0000,30.8648,38.3914],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_642;
      nLastStroke := 642;
    ENDIF
    ! stroke 643: source stroke 247, grey70
    IF nLastStroke < 643 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[135.240,233.261,15.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.1985,13.8994,48.4698,0.0000,27.6308,-40.3450],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_643;
      nLastStroke := 643;
    ENDIF
    ! stroke 644: source stroke 247, grey70
    IF nLastStroke < 644 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[137.220,238.809,15.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.6787,12.9685,49.6905,0.0000,27.3410,-39.8648],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_644;
      nLastStroke := 644;
    ENDIF
    ! stroke 645: source stroke 230, grey30
    IF nLastStroke < 645 THEN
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
      MoveAbsJ [[-21.1646,26.7846,29.9279,0.0000,33.2876,-46.1221],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_645;
      nLastStroke := 645;
    ENDIF
    ! stroke 646: source stroke 230, grey30
    IF nLastStroke < 646 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[0.100,184.616,15.000],[0.00000000,0.53274782,0.84627404,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.6048,25.7065,31.5826,0.0000,32.7108,-47.2222],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_646;
      nLastStroke := 646;
    ENDIF
    ! stroke 647: source stroke 155, grey30
    IF nLastStroke < 647 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[95.718,112.458,15.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.3209,33.6988,18.9573,0.0000,37.3439,-87.0371],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_647;
      nLastStroke := 647;
    ENDIF
    ! stroke 648: source stroke 155, grey30
    IF nLastStroke < 648 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[97.784,106.942,15.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.9609,34.5811,17.5175,0.0000,37.9014,-86.6771],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_648;
      nLastStroke := 648;
    ENDIF
    ! stroke 649: source stroke 164, grey30
    IF nLastStroke < 649 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[103.595,45.782,15.000],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.6980,45.1255,-0.2449,0.0000,45.1194,-9.5713],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_649;
      nLastStroke := 649;
    ENDIF
    ! stroke 650: source stroke 164, grey30
    IF nLastStroke < 650 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[98.752,42.430,15.000],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.2832,45.7960,-1.4040,0.0000,45.6080,-10.1564],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_650;
      nLastStroke := 650;
    ENDIF
    ! stroke 651: source stroke 168, grey30
    IF nLastStroke < 651 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[1.5736,54.2231,-16.2065,0.0000,51.9834,26.5682],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_651;
      nLastStroke := 651;
    ENDIF
    ! stroke 652: source stroke 168, grey30
    IF nLastStroke < 652 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.836,0.100,15.000],[0.00000000,0.84334557,0.53737161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.8980,54.1951,-16.1566,0.0000,51.9616,25.8882],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_652;
      nLastStroke := 652;
    ENDIF
    ! stroke 653: source stroke 244, grey30
    IF nLastStroke < 653 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[249.153,26.654,15.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.6970,51.9186,-12.1192,0.0000,50.2006,22.0459],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_653;
      nLastStroke := 653;
    ENDIF
    ! stroke 654: source stroke 244, grey30
    IF nLastStroke < 654 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[243.634,24.594,15.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.0116,52.0502,-12.3518,0.0000,50.3016,21.3605],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_654;
      nLastStroke := 654;
    ENDIF
    ! stroke 655: source stroke 215, grey30
    IF nLastStroke < 655 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[210.679,157.370,15.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.0396,27.9473,28.1251,0.0000,33.9276,38.0061],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_655;
      nLastStroke := 655;
    ENDIF
    ! stroke 656: source stroke 215, grey30
    IF nLastStroke < 656 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[216.556,157.766,15.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.9773,28.1224,27.8521,0.0000,34.0256,38.9438],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_656;
      nLastStroke := 656;
    ENDIF
    ! stroke 657: source stroke 189, grey30
    IF nLastStroke < 657 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[3.2861,22.8816,35.8379,0.0000,31.2805,5.0896],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_657;
      nLastStroke := 657;
    ENDIF
    ! stroke 658: source stroke 189, grey30
    IF nLastStroke < 658 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[138.141,176.330,15.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.3250,23.2548,35.2827,0.0000,31.4625,4.1285],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_658;
      nLastStroke := 658;
    ENDIF
    ! stroke 659: source stroke 211, grey50
    IF nLastStroke < 659 THEN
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
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[0.5008,16.9520,44.3441,0.0000,28.7039,66.7940],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_659;
      nLastStroke := 659;
    ENDIF
  ENDPROC
  PROC Stroke_544()
    MoveL [[206.089,150.042,5.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.089,150.042,0.000],[0.00000000,0.44557780,-0.89524322,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[208.161,223.192,5.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,15.000],[0.00000000,0.43555918,-0.90016010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_545()
    MoveL [[208.289,231.288,5.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.289,231.288,0.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[204.543,249.900,5.000],[0.00000000,0.59911110,-0.80066590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,15.000],[0.00000000,0.59911110,-0.80066590,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_546()
    MoveL [[214.025,232.630,5.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.025,232.630,0.000],[0.00000000,0.61122585,-0.79145623,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[210.511,249.900,5.000],[0.00000000,0.58664327,-0.80984546,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,15.000],[0.00000000,0.58664327,-0.80984546,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_547()
    MoveL [[189.157,233.463,5.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.157,233.463,0.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[199.175,178.251,5.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,15.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_548()
    MoveL [[196.050,236.692,5.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.050,236.692,0.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[203.518,177.535,5.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,15.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_549()
    MoveL [[203.429,234.825,5.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.429,234.825,0.000],[0.00000000,0.49525494,-0.86874769,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[207.333,179.731,5.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,15.000],[0.00000000,0.69930434,-0.71482406,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_550()
    MoveL [[204.510,210.296,5.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.510,210.296,0.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[201.951,150.844,5.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,15.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_551()
    MoveL [[198.622,210.488,5.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.622,210.488,0.000],[0.00000000,0.50233952,-0.86467046,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[196.070,151.186,5.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,15.000],[0.00000000,0.49130488,-0.87098767,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_552()
    MoveL [[249.900,115.799,5.000],[0.00000000,0.20855117,0.97801146,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,115.799,0.000],[0.00000000,0.20855117,0.97801146,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[212.614,112.898,5.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,15.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_553()
    MoveL [[249.900,121.700,5.000],[0.00000000,0.17256625,0.98499791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,121.700,0.000],[0.00000000,0.17256625,0.98499791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[212.092,118.766,5.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,15.000],[0.00000000,0.19706292,0.98039084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_554()
    MoveL [[132.229,0.100,5.000],[0.00000000,0.24036458,0.97068268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.229,0.100,0.000],[0.00000000,0.24036458,0.97068268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[133.077,28.302,5.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,15.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_555()
    MoveL [[138.121,0.100,5.000],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.121,0.100,0.000],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.248,5.554,-3.410],[0.00000000,0.50643612,-0.86227748,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.307,8.098,-5.000],[0.00000000,0.50546963,-0.86284439,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.374,11.008,-5.000],[0.00000000,0.50436335,-0.86349152,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.553,16.460,-5.000],[0.00000000,0.50228766,-0.86470059,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.647,19.318,-5.000],[0.00000000,0.50228766,-0.86470059,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.673,20.085,-5.000],[0.00000000,0.50201527,-0.86485875,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.743,22.239,-3.653],[0.00000000,0.50125027,-0.86530235,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.853,25.160,-1.827],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,0.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,5.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,15.000],[0.00000000,0.50021216,-0.86590288,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_556()
    MoveL [[138.661,30.048,5.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.661,30.048,0.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[150.494,59.205,5.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,15.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_557()
    MoveL [[143.278,26.390,5.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.278,26.390,0.000],[0.00000000,0.20609120,-0.97853279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[156.273,58.063,5.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,15.000],[0.00000000,0.43052082,-0.90258064,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_558()
    MoveL [[171.075,57.882,5.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[171.075,57.882,0.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[182.122,16.010,5.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,15.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_559()
    MoveL [[176.391,60.419,5.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.391,60.419,0.000],[0.00000000,0.69271525,-0.72121119,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[187.958,16.807,5.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,15.000],[0.00000000,0.57323406,-0.81939167,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_560()
    MoveL [[183.599,6.855,5.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.599,6.855,0.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[150.639,41.215,5.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,15.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_561()
    MoveL [[187.486,11.282,5.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.486,11.282,0.000],[0.00000000,0.82364764,-0.56710191,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[155.155,44.997,5.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,15.000],[0.00000000,0.77787216,-0.62842255,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_562()
    MoveL [[154.804,43.994,5.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.804,43.994,0.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[194.164,19.772,5.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,15.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_563()
    MoveL [[151.572,39.069,5.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[151.572,39.069,0.000],[0.00000000,0.86125868,-0.50816679,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[191.292,14.629,5.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,15.000],[0.00000000,0.87883799,-0.47712030,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_564()
    MoveL [[249.900,16.210,5.000],[0.00000000,0.55229641,-0.83364781,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.210,0.000],[0.00000000,0.55229641,-0.83364781,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[245.834,63.331,5.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,15.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_565()
    MoveL [[244.140,15.611,5.000],[0.00000000,0.55938229,-0.82890980,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[244.140,15.611,0.000],[0.00000000,0.55938229,-0.82890980,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[239.961,62.874,5.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,15.000],[0.00000000,0.54920521,-0.83568752,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_566()
    MoveL [[245.500,57.706,5.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.500,57.706,0.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[208.338,89.849,5.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,15.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_567()
    MoveL [[241.256,53.621,5.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.256,53.621,0.000],[0.00000000,0.79907625,-0.60122970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[204.786,85.149,5.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,15.000],[0.00000000,0.84388000,-0.53653196,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_568()
    MoveL [[193.944,89.566,5.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.944,89.566,0.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[233.881,71.989,5.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,15.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_569()
    MoveL [[197.526,94.243,5.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.526,94.243,0.000],[0.00000000,0.84212791,-0.53927784,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[235.409,77.678,5.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,15.000],[0.00000000,0.93089487,-0.36528720,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_570()
    MoveL [[236.672,114.797,5.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.672,114.797,0.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[196.210,106.558,5.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,15.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_571()
    MoveL [[235.923,120.640,5.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.923,120.640,0.000],[0.00000000,0.98402190,-0.17804746,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[194.349,112.147,5.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,15.000],[0.00000000,0.99664192,-0.08188340,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_572()
    MoveL [[187.980,165.838,5.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.980,165.838,0.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[229.171,149.417,5.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,15.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_573()
    MoveL [[190.661,171.083,5.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.661,171.083,0.000],[0.00000000,0.88744704,-0.46090970,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[230.903,155.047,5.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,15.000],[0.00000000,0.92418759,-0.38193887,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_574()
    MoveL [[225.905,163.548,5.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.905,163.548,0.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[183.550,170.239,5.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,15.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_575()
    MoveL [[225.390,157.680,5.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.390,157.680,0.000],[0.00000000,0.95923451,-0.28261133,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[182.047,164.543,5.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,15.000],[0.00000000,0.93170512,-0.36321559,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_576()
    MoveL [[157.737,189.883,5.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[157.737,189.883,0.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[124.106,249.900,5.000],[0.00000000,0.64779954,-0.76181084,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,15.000],[0.00000000,0.64779954,-0.76181084,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_577()
    MoveL [[162.010,193.937,5.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.010,193.937,0.000],[0.00000000,0.79696348,-0.60402749,0.00000000],[0,0,-3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[130.295,249.900,5.000],[0.00000000,0.66293941,-0.74867305,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,15.000],[0.00000000,0.66293941,-0.74867305,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_578()
    MoveL [[142.821,172.817,5.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.821,172.817,0.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[165.883,120.774,5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,15.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_579()
    MoveL [[135.249,173.591,5.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.249,173.591,0.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[161.788,114.358,5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,15.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_580()
    MoveL [[128.899,169.395,5.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.899,169.395,0.000],[0.00000000,0.55721531,-0.83036805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[154.556,111.986,5.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,15.000],[0.00000000,0.71770110,-0.69635129,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_581()
    MoveL [[165.869,102.556,5.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.869,102.556,0.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[118.047,63.212,5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.047,63.212,15.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_582()
    MoveL [[169.666,100.329,5.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.666,100.329,0.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[121.360,56.359,5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.360,56.359,15.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_583()
    MoveL [[171.195,96.202,5.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[171.195,96.202,0.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[128.264,53.154,5.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.264,53.154,15.000],[0.00000000,0.08169897,-0.99665705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_584()
    MoveL [[138.937,64.646,5.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.937,64.646,0.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[135.916,29.983,5.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,15.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_585()
    MoveL [[133.058,65.021,5.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.058,65.021,0.000],[0.00000000,0.48886397,-0.87236003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[130.072,30.719,5.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,15.000],[0.00000000,0.46175696,-0.88700649,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_586()
    MoveL [[146.867,54.786,5.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.867,54.786,0.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[96.829,41.790,5.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,15.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_587()
    MoveL [[145.686,60.557,5.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[145.686,60.557,0.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[94.945,47.371,5.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,15.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_588()
    MoveL [[108.553,82.044,5.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[108.553,82.044,0.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[91.989,109.991,5.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,15.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_589()
    MoveL [[104.268,78.002,5.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[104.268,78.002,0.000],[0.00000000,0.60524866,0.79603647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[86.382,108.188,5.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,15.000],[0.00000000,0.76597856,0.64286612,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_590()
    MoveL [[82.259,98.292,5.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.259,98.292,0.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[65.454,132.138,5.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,15.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_591()
    MoveL [[77.669,94.600,5.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.669,94.600,0.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[59.802,130.479,5.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,15.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_592()
    MoveL [[54.621,127.702,5.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[54.621,127.702,0.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[36.197,177.013,5.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,15.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_593()
    MoveL [[60.322,129.185,5.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.322,129.185,0.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[41.479,179.620,5.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,15.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_594()
    MoveL [[68.688,179.972,5.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.688,179.972,0.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[68.029,142.173,5.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,15.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_595()
    MoveL [[62.798,180.066,5.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.798,180.066,0.000],[0.00000000,0.86042182,0.50958246,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[62.139,142.290,5.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,15.000],[0.00000000,0.86142315,0.50788794,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_596()
    MoveL [[80.180,159.490,5.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.180,159.490,0.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[36.045,185.907,5.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,15.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_597()
    MoveL [[77.889,154.063,5.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.889,154.063,0.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[32.091,181.541,5.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,15.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_598()
    MoveL [[31.159,205.396,5.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.159,205.396,0.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[20.202,245.680,5.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,15.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_599()
    MoveL [[36.595,207.666,5.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.595,207.666,0.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[26.024,246.574,5.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,15.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_600()
    MoveL [[24.551,244.424,5.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.551,244.424,0.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[34.671,207.304,5.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,15.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_601()
    MoveL [[19.095,242.205,5.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.095,242.205,0.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[28.857,206.358,5.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,15.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_602()
    MoveL [[20.197,220.550,5.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.197,220.550,0.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[3.500,249.900,5.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,15.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_603()
    MoveL [[24.785,224.245,5.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.785,224.245,0.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[9.768,249.900,5.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,15.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_604()
    MoveL [[17.249,200.545,5.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.249,200.545,0.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[38.226,168.421,5.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,15.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_605()
    MoveL [[12.019,197.833,5.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[12.019,197.833,0.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[33.592,164.784,5.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,15.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_606()
    MoveL [[87.182,183.930,5.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.182,183.930,0.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[92.101,150.819,5.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,15.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_607()
    MoveL [[81.362,183.020,5.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.362,183.020,0.000],[0.00000000,0.81374613,0.58122047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[86.267,150.004,5.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,15.000],[0.00000000,0.81846777,0.57455244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_608()
    MoveL [[144.667,66.522,5.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.667,66.522,0.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[188.068,79.661,5.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,15.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_609()
    MoveL [[146.743,61.009,5.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.743,61.009,0.000],[0.00000000,0.99803588,-0.06264495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[189.310,73.903,5.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,15.000],[0.00000000,0.99069173,-0.13612456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_610()
    MoveL [[197.406,153.711,5.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.406,153.711,0.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[197.062,199.487,5.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,15.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_611()
    MoveL [[191.516,153.650,5.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.516,153.650,0.000],[0.00000000,0.85364389,0.52085709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[191.171,199.453,5.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,15.000],[0.00000000,0.85485730,0.51886318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_612()
    MoveL [[199.903,190.753,5.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.903,190.753,0.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[153.955,189.664,5.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,15.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_613()
    MoveL [[199.986,184.863,5.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.986,184.863,0.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[154.162,183.777,5.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,15.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_614()
    MoveL [[135.103,233.598,5.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.103,233.598,0.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[92.526,249.328,5.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,15.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_615()
    MoveL [[137.038,239.161,5.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.038,239.161,0.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[106.759,249.900,5.000],[0.00000000,0.37984844,0.92504874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[106.759,249.900,15.000],[0.00000000,0.37984844,0.92504874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_616()
    MoveL [[111.018,249.900,5.000],[0.00000000,0.84882408,0.52867541,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.018,249.900,0.000],[0.00000000,0.84882408,0.52867541,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[111.857,216.201,5.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,15.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_617()
    MoveL [[105.125,249.900,5.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.125,249.900,0.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[105.968,216.062,5.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,15.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_618()
    MoveL [[115.793,242.670,5.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[115.793,242.670,0.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[78.009,221.958,5.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,15.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_619()
    MoveL [[113.981,248.275,5.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[113.981,248.275,0.000],[0.00000000,0.99626667,-0.08632909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[74.172,226.427,5.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,15.000],[0.00000000,0.99373134,0.11179453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_620()
    MoveL [[79.568,234.692,5.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.568,234.692,0.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[77.159,182.303,5.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,15.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_621()
    MoveL [[73.690,235.074,5.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.690,235.074,0.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[71.272,182.514,5.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,15.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_622()
    MoveL [[37.264,183.720,5.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[37.264,183.720,0.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[51.694,144.219,5.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,15.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_623()
    MoveL [[31.663,181.895,5.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.663,181.895,0.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[46.271,141.919,5.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,15.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_624()
    MoveL [[45.263,138.213,5.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.263,138.213,0.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[33.143,179.445,5.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,15.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_625()
    MoveL [[50.917,139.866,5.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.917,139.866,0.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[38.791,181.115,5.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.791,181.115,15.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_626()
    MoveL [[130.250,176.307,5.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.250,176.307,0.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[165.333,131.298,5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.333,131.298,15.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_627()
    MoveL [[125.849,176.271,5.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.849,176.271,0.000],[0.00000000,0.65222648,0.75802416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[163.076,124.029,5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,15.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_628()
    MoveL [[122.466,173.456,5.000],[0.00000000,0.65222648,0.75802416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.466,173.456,0.000],[0.00000000,0.65222648,0.75802416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.482,170.681,-1.847],[0.00000000,0.65222648,0.75802416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.208,168.699,-3.166],[0.00000000,0.65934012,0.75184480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.858,166.692,-4.485],[0.00000000,0.67167115,0.74084942,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[124.875,166.639,-4.519],[0.00000000,0.67180859,0.74072479,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[125.112,165.907,-5.000],[0.00000000,0.67186805,0.74067086,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[125.509,164.684,-5.000],[0.00000000,0.67197249,0.74057611,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[126.195,162.747,-5.000],[0.00000000,0.67229134,0.74028667,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[126.212,162.697,-5.000],[0.00000000,0.67242728,0.74016319,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[126.881,160.809,-5.000],[0.00000000,0.67229979,0.74027900,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.603,158.941,-5.000],[0.00000000,0.67232844,0.74025297,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[127.621,158.894,-5.000],[0.00000000,0.67246227,0.74013140,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[128.325,157.073,-5.000],[0.00000000,0.67202601,0.74052754,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[129.084,155.275,-5.000],[0.00000000,0.67174642,0.74078117,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[129.103,155.231,-5.000],[0.00000000,0.67187740,0.74066238,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[129.844,153.476,-5.000],[0.00000000,0.67111444,0.74135376,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[130.641,151.746,-5.000],[0.00000000,0.67050792,0.74190237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[130.660,151.705,-5.000],[0.00000000,0.67063519,0.74178733,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[131.439,150.016,-5.000],[0.00000000,0.66952759,0.74278718,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[132.276,148.354,-5.000],[0.00000000,0.66857530,0.74364445,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[132.295,148.318,-5.000],[0.00000000,0.66869789,0.74353422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[133.113,146.693,-5.000],[0.00000000,0.66722844,0.74485315,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[133.991,145.100,-5.000],[0.00000000,0.66591217,0.74603015,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[134.010,145.067,-5.000],[0.00000000,0.66602898,0.74592586,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[134.869,143.507,-5.000],[0.00000000,0.66418220,0.74757073,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[135.790,141.982,-5.000],[0.00000000,0.66248542,0.74907481,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[135.808,141.952,-5.000],[0.00000000,0.66259528,0.74897763,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[136.711,140.457,-5.000],[0.00000000,0.66035877,0.75095026,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[137.675,139.001,-5.000],[0.00000000,0.65826799,0.75278367,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[137.692,138.975,-5.000],[0.00000000,0.65836964,0.75269477,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[138.640,137.544,-5.000],[0.00000000,0.65573575,0.75499048,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[139.650,136.157,-5.000],[0.00000000,0.65324228,0.75714894,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[139.666,136.135,-5.000],[0.00000000,0.65333444,0.75706943,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[140.661,134.770,-5.000],[0.00000000,0.65030230,0.75967553,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[141.718,133.452,-5.000],[0.00000000,0.64740438,0.76214668,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[141.733,133.434,-5.000],[0.00000000,0.64748575,0.76207756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[142.776,132.134,-5.000],[0.00000000,0.64406363,0.76497192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[143.883,130.888,-5.000],[0.00000000,0.64076886,0.76773385,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[144.441,130.259,-5.000],[0.00000000,0.64391794,0.76509456,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[144.990,129.641,-5.000],[0.00000000,0.63960051,0.76870748,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[145.562,129.045,-5.000],[0.00000000,0.63530621,0.77226033,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[145.565,129.042,-5.000],[0.00000000,0.63532209,0.77224727,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[146.134,128.449,-5.000],[0.00000000,0.63336118,0.77385633,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[146.719,127.871,-5.000],[0.00000000,0.63142960,0.77543321,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[146.721,127.868,-5.000],[0.00000000,0.63144378,0.77542166,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[147.304,127.293,-5.000],[0.00000000,0.62940007,0.77708143,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[147.901,126.733,-5.000],[0.00000000,0.62738483,0.77870937,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[147.904,126.731,-5.000],[0.00000000,0.62739726,0.77869935,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[148.499,126.174,-5.000],[0.00000000,0.62527705,0.78040285,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[149.110,125.633,-5.000],[0.00000000,0.62318451,0.78207484,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[149.721,125.093,-5.000],[0.00000000,0.61073661,0.79183381,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[150.328,124.637,-5.000],[0.00000000,0.59581835,0.80311923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[150.373,124.603,-4.965],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[156.725,119.833,0.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.725,119.833,5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.725,119.833,15.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_629()
    MoveL [[173.331,73.404,5.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.331,73.404,0.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[177.487,74.351,-2.664],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[179.030,74.703,-3.653],[0.00000000,0.13509295,0.99083293,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[180.580,75.025,-4.642],[0.00000000,0.13991783,0.99016312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[181.140,75.141,-5.000],[0.00000000,0.14260885,0.98977913,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[182.129,75.347,-5.000],[0.00000000,0.14735911,0.98908306,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[183.688,75.622,-5.000],[0.00000000,0.15479206,0.98794707,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[183.988,75.675,-5.000],[0.00000000,0.15479206,0.98794707,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[185.846,76.003,-5.000],[0.00000000,0.16027484,0.98707243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[187.711,76.289,-5.000],[0.00000000,0.16575267,0.98616736,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[188.008,76.335,-5.000],[0.00000000,0.16575267,0.98616736,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[190.170,76.667,-5.000],[0.00000000,0.16995507,0.98545181,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.338,76.962,-5.000],[0.00000000,0.17415438,0.98471836,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[192.633,77.003,-5.000],[0.00000000,0.17415438,0.98471836,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[195.096,77.338,-5.000],[0.00000000,0.17747574,0.98412518,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.563,77.640,-5.000],[0.00000000,0.18079508,0.98352079,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.857,77.676,-5.000],[0.00000000,0.18079508,0.98352079,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[200.619,78.015,-5.000],[0.00000000,0.18348508,0.98302250,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.384,78.323,-5.000],[0.00000000,0.18617370,0.98251685,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[203.833,78.373,-5.000],[0.00000000,0.18617370,0.98251685,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[204.596,78.458,-5.000],[0.00000000,0.18647875,0.98245899,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.737,78.696,-3.653],[0.00000000,0.18733508,0.98229607,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.643,79.006,-1.827],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.549,79.316,0.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.549,79.316,5.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.549,79.316,15.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_630()
    MoveL [[172.021,79.147,5.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[172.021,79.147,0.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.074,80.071,-2.598],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.720,80.447,-3.653],[0.00000000,0.13506782,0.99083636,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.373,80.790,-4.708],[0.00000000,0.13986759,0.99017022,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[179.830,80.885,-5.000],[0.00000000,0.14193153,0.98987648,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[181.025,81.133,-5.000],[0.00000000,0.14732458,0.98908820,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[182.688,81.427,-5.000],[0.00000000,0.15477320,0.98795003,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[182.958,81.474,-5.000],[0.00000000,0.15477320,0.98795003,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[184.891,81.816,-5.000],[0.00000000,0.16026136,0.98707462,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[186.832,82.114,-5.000],[0.00000000,0.16574457,0.98616872,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[187.110,82.156,-5.000],[0.00000000,0.16574457,0.98616872,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[189.328,82.497,-5.000],[0.00000000,0.16994909,0.98545284,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.552,82.800,-5.000],[0.00000000,0.17415052,0.98471904,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[191.835,82.839,-5.000],[0.00000000,0.17415052,0.98471904,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[194.342,83.180,-5.000],[0.00000000,0.17747282,0.98412570,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.853,83.488,-5.000],[0.00000000,0.18079310,0.98352115,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[197.139,83.523,-5.000],[0.00000000,0.18079310,0.98352115,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[199.936,83.866,-5.000],[0.00000000,0.18348354,0.98302278,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.737,84.178,-5.000],[0.00000000,0.18617260,0.98251705,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[203.208,84.230,-5.000],[0.00000000,0.18617260,0.98251705,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[203.971,84.315,-5.000],[0.00000000,0.18647780,0.98245917,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.113,84.554,-3.653],[0.00000000,0.18733454,0.98229617,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.019,84.864,-1.827],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.925,85.173,0.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.925,85.173,5.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.925,85.173,15.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_631()
    MoveL [[204.189,81.645,5.000],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.189,81.645,0.000],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.103,78.439,-2.708],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[208.120,77.319,-3.653],[0.00000000,0.60745491,0.79435416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[209.166,76.226,-4.599],[0.00000000,0.60229388,0.79827444,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[209.610,75.762,-5.000],[0.00000000,0.59803323,0.80147131,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[210.212,75.134,-5.000],[0.00000000,0.59223195,0.80576753,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[211.312,74.095,-5.000],[0.00000000,0.58207681,0.81313381,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[211.333,74.074,-5.000],[0.00000000,0.58207681,0.81313381,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[212.455,73.015,-5.000],[0.00000000,0.57230862,0.82003832,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[213.625,72.010,-5.000],[0.00000000,0.56245853,0.82682549,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[213.651,71.989,-5.000],[0.00000000,0.56245853,0.82682549,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[214.846,70.962,-5.000],[0.00000000,0.55302349,0.83316566,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[216.088,69.991,-5.000],[0.00000000,0.54351698,0.83939817,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[216.116,69.969,-5.000],[0.00000000,0.54351698,0.83939817,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[217.387,68.975,-5.000],[0.00000000,0.53444316,0.84520442,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[218.698,68.038,-5.000],[0.00000000,0.52530731,0.85091259,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[218.731,68.015,-5.000],[0.00000000,0.52530731,0.85091259,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[220.074,67.054,-5.000],[0.00000000,0.51661261,0.85621925,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[221.456,66.149,-5.000],[0.00000000,0.50786431,0.86143708,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[221.492,66.125,-5.000],[0.00000000,0.50786431,0.86143708,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[222.909,65.197,-5.000],[0.00000000,0.49955793,0.86628048,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[224.362,64.323,-5.000],[0.00000000,0.49120536,0.87104380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[224.400,64.300,-5.000],[0.00000000,0.49120536,0.87104380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[225.891,63.403,-5.000],[0.00000000,0.48328923,0.87546074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[227.134,62.716,-5.000],[0.00000000,0.47679939,0.87901214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[227.414,62.561,-4.800],[0.00000000,0.47533340,0.87980575,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[227.455,62.538,-4.770],[0.00000000,0.47533340,0.87980575,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[229.019,61.673,-3.653],[0.00000000,0.47151468,0.88185821,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.598,60.835,-2.536],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.183,58.933,0.000],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[234.183,58.933,5.000],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[234.183,58.933,15.000],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_632()
    MoveL [[208.549,85.607,5.000],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.549,85.607,0.000],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.564,82.288,-2.802],[0.00000000,0.61259043,0.79040051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[212.480,81.281,-3.653],[0.00000000,0.60744905,0.79435864,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[213.421,80.297,-4.504],[0.00000000,0.60228208,0.79828334,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[213.970,79.724,-5.000],[0.00000000,0.59643037,0.80266482,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[214.363,79.314,-5.000],[0.00000000,0.59222020,0.80577617,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[215.352,78.379,-5.000],[0.00000000,0.58206512,0.81314217,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[215.379,78.353,-5.000],[0.00000000,0.58206512,0.81314217,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[216.395,77.393,-5.000],[0.00000000,0.57229715,0.82004633,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[217.456,76.483,-5.000],[0.00000000,0.56244729,0.82683314,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[217.487,76.456,-5.000],[0.00000000,0.56244729,0.82683314,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[218.579,75.520,-5.000],[0.00000000,0.55301259,0.83317290,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[219.712,74.633,-5.000],[0.00000000,0.54350643,0.83940500,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[219.746,74.607,-5.000],[0.00000000,0.54350643,0.83940500,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[220.913,73.694,-5.000],[0.00000000,0.53443303,0.84521083,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[222.119,72.832,-5.000],[0.00000000,0.52529761,0.85091858,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[222.157,72.805,-5.000],[0.00000000,0.52529761,0.85091858,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[223.401,71.916,-5.000],[0.00000000,0.51660337,0.85622483,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[224.679,71.078,-5.000],[0.00000000,0.50785554,0.86144225,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[224.721,71.051,-5.000],[0.00000000,0.50785554,0.86144225,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[226.041,70.186,-5.000],[0.00000000,0.49954962,0.86628527,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[227.393,69.373,-5.000],[0.00000000,0.49119752,0.87104822,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[227.437,69.346,-5.000],[0.00000000,0.49119752,0.87104822,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[228.834,68.506,-5.000],[0.00000000,0.48328185,0.87546482,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[229.895,67.920,-5.000],[0.00000000,0.47736692,0.87870406,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[230.260,67.718,-4.739],[0.00000000,0.47532648,0.87980949,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[230.307,67.692,-4.705],[0.00000000,0.47532648,0.87980949,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[231.781,66.877,-3.653],[0.00000000,0.47151121,0.88186007,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[233.268,66.088,-2.601],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[236.944,64.137,0.000],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.944,64.137,5.000],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.944,64.137,15.000],[0.00000000,0.46768709,0.88389410,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_633()
    MoveL [[219.923,68.709,5.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.923,68.709,0.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.777,68.357,-2.600],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[214.099,68.215,-3.653],[0.00000000,0.19987743,0.97982091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[212.420,68.078,-4.706],[0.00000000,0.20061046,0.97967109,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[211.951,68.040,-5.000],[0.00000000,0.20092909,0.97960579,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[210.741,67.941,-5.000],[0.00000000,0.20175165,0.97943671,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[209.061,67.811,-5.000],[0.00000000,0.20289257,0.97920100,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[208.773,67.789,-5.000],[0.00000000,0.20289257,0.97920100,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[206.805,67.638,-5.000],[0.00000000,0.20373920,0.97902520,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[204.837,67.493,-5.000],[0.00000000,0.20458568,0.97884866,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[204.548,67.472,-5.000],[0.00000000,0.20458568,0.97884866,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.291,67.306,-5.000],[0.00000000,0.20523876,0.97871193,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.034,67.146,-5.000],[0.00000000,0.20589176,0.97857477,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[199.745,67.125,-5.000],[0.00000000,0.20589176,0.97857477,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.198,66.945,-5.000],[0.00000000,0.20641086,0.97846541,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.651,66.770,-5.000],[0.00000000,0.20692990,0.97835577,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[194.361,66.750,-5.000],[0.00000000,0.20692990,0.97835577,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.524,66.555,-5.000],[0.00000000,0.20735240,0.97826631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.687,66.365,-5.000],[0.00000000,0.20777487,0.97817667,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[188.186,66.331,-5.000],[0.00000000,0.20777487,0.97817667,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[187.420,66.280,-5.000],[0.00000000,0.20782295,0.97816646,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[185.270,66.136,-3.653],[0.00000000,0.20795795,0.97813777,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.354,65.943,-1.827],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.437,65.750,0.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.437,65.750,5.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.437,65.750,15.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_634()
    MoveL [[219.426,74.578,5.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.426,74.578,0.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.264,74.226,-2.610],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[213.601,74.085,-3.653],[0.00000000,0.19987799,0.97982079,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[211.939,73.949,-4.696],[0.00000000,0.20061159,0.97967086,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[211.454,73.909,-5.000],[0.00000000,0.20094432,0.97960266,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[210.276,73.813,-5.000],[0.00000000,0.20175243,0.97943655,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[208.612,73.685,-5.000],[0.00000000,0.20289300,0.97920091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[208.320,73.662,-5.000],[0.00000000,0.20289300,0.97920091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[206.364,73.512,-5.000],[0.00000000,0.20373951,0.97902513,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[204.408,73.368,-5.000],[0.00000000,0.20458587,0.97884862,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[204.116,73.347,-5.000],[0.00000000,0.20458587,0.97884862,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[201.868,73.181,-5.000],[0.00000000,0.20523890,0.97871190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.619,73.022,-5.000],[0.00000000,0.20589185,0.97857475,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[199.328,73.001,-5.000],[0.00000000,0.20589185,0.97857475,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[196.788,72.821,-5.000],[0.00000000,0.20641092,0.97846540,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.248,72.647,-5.000],[0.00000000,0.20692994,0.97835576,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[193.957,72.627,-5.000],[0.00000000,0.20692994,0.97835576,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[191.126,72.432,-5.000],[0.00000000,0.20735244,0.97826631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.294,72.243,-5.000],[0.00000000,0.20777490,0.97817667,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[187.796,72.209,-5.000],[0.00000000,0.20777490,0.97817667,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[187.030,72.158,-5.000],[0.00000000,0.20782298,0.97816645,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.880,72.014,-3.653],[0.00000000,0.20795796,0.97813776,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.964,71.821,-1.827],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.048,71.628,0.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.048,71.628,5.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.048,71.628,15.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_635()
    MoveL [[224.420,162.773,5.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[224.420,162.773,0.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.508,163.017,-1.827],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.595,163.260,-3.653],[0.00000000,0.28228925,0.95932934,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.449,163.454,-5.000],[0.00000000,0.28351121,0.95896892,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.685,163.524,-5.000],[0.00000000,0.28394635,0.95884017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.471,163.634,-5.000],[0.00000000,0.28394635,0.95884017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[210.948,163.953,-5.000],[0.00000000,0.28767515,0.95772805,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.431,164.327,-5.000],[0.00000000,0.29139959,0.95660142,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[207.130,164.359,-5.000],[0.00000000,0.29139959,0.95660142,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[203.913,164.701,-5.000],[0.00000000,0.29579838,0.95525039,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.704,165.102,-5.000],[0.00000000,0.30019092,0.95387914,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[200.404,165.139,-5.000],[0.00000000,0.30019092,0.95387914,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[197.494,165.503,-5.000],[0.00000000,0.30545360,0.95220696,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.593,165.930,-5.000],[0.00000000,0.31070696,0.95050575,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[194.583,165.932,-5.000],[0.00000000,0.31070696,0.95050575,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[193.824,166.044,-5.000],[0.00000000,0.31150507,0.95024449,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.692,166.358,-3.653],[0.00000000,0.31374455,0.94950743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.806,166.821,-1.827],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.921,167.285,0.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.921,167.285,5.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.921,167.285,15.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_636()
    MoveL [[223.929,156.903,5.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[223.929,156.903,0.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.017,157.146,-1.827],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.105,157.390,-3.653],[0.00000000,0.28228999,0.95932912,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.958,157.584,-5.000],[0.00000000,0.28351249,0.95896855,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.194,157.654,-5.000],[0.00000000,0.28394782,0.95883973,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.945,157.767,-5.000],[0.00000000,0.28394782,0.95883973,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[210.373,158.090,-5.000],[0.00000000,0.28767706,0.95772747,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.806,158.469,-5.000],[0.00000000,0.29140195,0.95660070,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[206.515,158.500,-5.000],[0.00000000,0.29140195,0.95660070,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[203.239,158.849,-5.000],[0.00000000,0.29580155,0.95524941,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.971,159.257,-5.000],[0.00000000,0.30019488,0.95387789,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[199.683,159.293,-5.000],[0.00000000,0.30019488,0.95387789,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[196.702,159.665,-5.000],[0.00000000,0.30545906,0.95220521,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.730,160.104,-5.000],[0.00000000,0.31071392,0.95050348,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[193.649,160.116,-5.000],[0.00000000,0.31071392,0.95050348,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[192.890,160.228,-5.000],[0.00000000,0.31151111,0.95024251,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[190.758,160.542,-3.653],[0.00000000,0.31374802,0.94950628,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.873,161.005,-1.827],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.987,161.468,0.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[184.987,161.468,5.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[184.987,161.468,15.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_637()
    MoveL [[201.160,198.859,5.000],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.160,198.859,0.000],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.048,194.905,-2.472],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.994,193.017,-3.653],[0.00000000,0.86318559,0.50488676,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.946,191.128,-4.834],[0.00000000,0.86281063,0.50552727,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[200.940,190.862,-5.000],[0.00000000,0.86272946,0.50566578,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[200.898,189.239,-5.000],[0.00000000,0.86223270,0.50651236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[200.859,187.350,-5.000],[0.00000000,0.86165365,0.50749678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.852,187.004,-5.000],[0.00000000,0.86165365,0.50749678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.806,184.769,-5.000],[0.00000000,0.86122795,0.50821887,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.767,182.534,-5.000],[0.00000000,0.86080164,0.50894061,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.761,182.188,-5.000],[0.00000000,0.86080164,0.50894061,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.716,179.607,-5.000],[0.00000000,0.86047504,0.50949260,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.677,177.027,-5.000],[0.00000000,0.86014809,0.51004437,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.672,176.682,-5.000],[0.00000000,0.86014809,0.51004437,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[200.629,173.756,-5.000],[0.00000000,0.85988961,0.51048002,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.591,170.830,-5.000],[0.00000000,0.85963091,0.51091554,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[200.583,170.137,-5.000],[0.00000000,0.85963091,0.51091554,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[200.573,169.370,-5.000],[0.00000000,0.85960202,0.51096416,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.545,167.215,-3.653],[0.00000000,0.85952088,0.51110064,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.510,164.292,-1.827],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.475,161.370,0.000],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.475,161.370,5.000],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.475,161.370,15.000],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_638()
    MoveL [[195.271,199.026,5.000],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.271,199.026,0.000],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.160,195.088,-2.462],[0.00000000,0.86356007,0.50424598,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.106,193.183,-3.653],[0.00000000,0.86318585,0.50488631,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.058,191.279,-4.844],[0.00000000,0.86281116,0.50552637,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[195.051,191.029,-5.000],[0.00000000,0.86273550,0.50565547,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[195.009,189.374,-5.000],[0.00000000,0.86223306,0.50651174,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[194.970,187.469,-5.000],[0.00000000,0.86165384,0.50749646,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[194.963,187.127,-5.000],[0.00000000,0.86165384,0.50749646,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[194.916,184.881,-5.000],[0.00000000,0.86122808,0.50821864,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.877,182.634,-5.000],[0.00000000,0.86080172,0.50894047,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[194.871,182.291,-5.000],[0.00000000,0.86080172,0.50894047,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[194.826,179.702,-5.000],[0.00000000,0.86047510,0.50949249,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.787,177.113,-5.000],[0.00000000,0.86014813,0.51004431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[194.782,176.769,-5.000],[0.00000000,0.86014813,0.51004431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[194.739,173.837,-5.000],[0.00000000,0.85988964,0.51047997,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.701,170.904,-5.000],[0.00000000,0.85963093,0.51091551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[194.692,170.207,-5.000],[0.00000000,0.85963093,0.51091551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[194.682,169.440,-5.000],[0.00000000,0.85960203,0.51096413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[194.655,167.285,-3.653],[0.00000000,0.85952089,0.51110062,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.620,164.363,-1.827],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.585,161.441,0.000],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.585,161.441,5.000],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.585,161.441,15.000],[0.00000000,0.85941080,0.51128571,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_639()
    MoveL [[196.413,142.582,5.000],[0.00000000,0.76287402,0.64654715,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.413,142.582,0.000],[0.00000000,0.76287402,0.64654715,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.943,147.006,-2.914],[0.00000000,0.76287402,0.64654715,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[194.570,148.129,-3.653],[0.00000000,0.76562011,0.64329297,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[194.216,149.257,-4.392],[0.00000000,0.76835231,0.64002713,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[193.926,150.185,-5.000],[0.00000000,0.77243368,0.63509544,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[193.863,150.386,-5.000],[0.00000000,0.77331151,0.63402627,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[193.544,151.524,-5.000],[0.00000000,0.77822385,0.62798698,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[193.523,151.601,-5.000],[0.00000000,0.77822385,0.62798698,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[193.183,152.816,-5.000],[0.00000000,0.78455459,0.62005975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[192.893,154.044,-5.000],[0.00000000,0.79080460,0.61206870,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[192.548,155.505,-5.000],[0.00000000,0.79080460,0.61206870,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[191.912,158.194,-5.000],[0.00000000,0.79762258,0.60315688,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.398,160.909,-5.000],[0.00000000,0.80434014,0.59416912,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.338,161.225,-5.000],[0.00000000,0.80434014,0.59416912,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[190.764,164.256,-5.000],[0.00000000,0.80977656,0.58673837,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.303,167.306,-5.000],[0.00000000,0.81514434,0.57925789,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[190.181,168.105,-5.000],[0.00000000,0.81514434,0.57925789,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[190.067,168.864,-5.000],[0.00000000,0.81575265,0.57840091,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[189.744,170.994,-3.653],[0.00000000,0.81745567,0.57599152,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.352,173.891,-1.827],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.961,176.787,0.000],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.961,176.787,5.000],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.961,176.787,15.000],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_640()
    MoveL [[190.823,140.724,5.000],[0.00000000,0.76287402,0.64654715,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.823,140.724,0.000],[0.00000000,0.76287402,0.64654715,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.383,145.057,-2.853],[0.00000000,0.76287402,0.64654715,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[188.980,146.271,-3.653],[0.00000000,0.76561384,0.64330043,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[188.597,147.493,-4.453],[0.00000000,0.76833984,0.64004210,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[188.335,148.328,-5.000],[0.00000000,0.77173704,0.63594178,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[188.214,148.714,-5.000],[0.00000000,0.77330091,0.63403919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[187.870,149.946,-5.000],[0.00000000,0.77821509,0.62799783,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[187.851,150.012,-5.000],[0.00000000,0.77821509,0.62799783,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[187.488,151.311,-5.000],[0.00000000,0.78453952,0.62007882,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[187.178,152.624,-5.000],[0.00000000,0.79078337,0.61209612,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[186.819,154.143,-5.000],[0.00000000,0.79078337,0.61209612,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[186.149,156.975,-5.000],[0.00000000,0.79760638,0.60317830,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.608,159.835,-5.000],[0.00000000,0.80432882,0.59418444,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[185.553,160.123,-5.000],[0.00000000,0.80432882,0.59418444,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[184.957,163.272,-5.000],[0.00000000,0.80976777,0.58675051,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.477,166.439,-5.000],[0.00000000,0.81513801,0.57926680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[184.344,167.316,-5.000],[0.00000000,0.81513801,0.57926680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.229,168.075,-5.000],[0.00000000,0.81574716,0.57840865,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.906,170.206,-3.653],[0.00000000,0.81745252,0.57599599,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.515,173.102,-1.827],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.123,175.998,0.000],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.123,175.998,5.000],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.123,175.998,15.000],[0.00000000,0.81975391,0.57271592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_641()
    MoveL [[191.876,189.783,5.000],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.876,189.783,0.000],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.848,192.706,-1.827],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.820,195.628,-3.653],[0.00000000,0.85382323,0.52056305,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.799,197.783,-5.000],[0.00000000,0.85378460,0.52062641,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.791,198.550,-5.000],[0.00000000,0.85377084,0.52064898,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[191.785,199.213,-5.000],[0.00000000,0.85377084,0.52064898,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[191.756,202.156,-5.000],[0.00000000,0.85364883,0.52084900,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.724,205.098,-5.000],[0.00000000,0.85352677,0.52104900,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.720,205.419,-5.000],[0.00000000,0.85352677,0.52104900,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.692,208.041,-5.000],[0.00000000,0.85337466,0.52129808,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.660,210.662,-5.000],[0.00000000,0.85322248,0.52154712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.656,210.983,-5.000],[0.00000000,0.85322248,0.52154712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.629,213.283,-5.000],[0.00000000,0.85302758,0.52186583,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.598,215.583,-5.000],[0.00000000,0.85283256,0.52218447,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.593,215.904,-5.000],[0.00000000,0.85283256,0.52218447,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.567,217.883,-5.000],[0.00000000,0.85257386,0.52260675,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[191.536,219.862,-5.000],[0.00000000,0.85231494,0.52302891,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.531,220.182,-5.000],[0.00000000,0.85231494,0.52302891,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[191.505,221.841,-5.000],[0.00000000,0.85195496,0.52361507,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[191.484,223.004,-5.000],[0.00000000,0.85170230,0.52402595,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[191.475,223.500,-4.690],[0.00000000,0.85159458,0.52420098,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[191.445,225.159,-3.653],[0.00000000,0.85135604,0.52458830,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[191.411,226.818,-2.616],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[191.328,231.003,0.000],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.328,231.003,5.000],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.328,231.003,15.000],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_642()
    MoveL [[185.985,189.727,5.000],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.985,189.727,0.000],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.958,192.650,-1.827],[0.00000000,0.85387562,0.52047712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.930,195.572,-3.653],[0.00000000,0.85382323,0.52056305,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.908,197.727,-5.000],[0.00000000,0.85378460,0.52062640,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[185.901,198.494,-5.000],[0.00000000,0.85377084,0.52064897,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[185.894,199.155,-5.000],[0.00000000,0.85377084,0.52064897,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[185.865,202.095,-5.000],[0.00000000,0.85364883,0.52084899,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.833,205.034,-5.000],[0.00000000,0.85352677,0.52104899,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.830,205.356,-5.000],[0.00000000,0.85352677,0.52104899,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.801,207.973,-5.000],[0.00000000,0.85337467,0.52129806,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.770,210.591,-5.000],[0.00000000,0.85322250,0.52154709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.766,210.913,-5.000],[0.00000000,0.85322250,0.52154709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.739,213.208,-5.000],[0.00000000,0.85302761,0.52186579,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.708,215.503,-5.000],[0.00000000,0.85283260,0.52218441,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.703,215.825,-5.000],[0.00000000,0.85283260,0.52218441,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.677,217.798,-5.000],[0.00000000,0.85257392,0.52260666,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[185.646,219.770,-5.000],[0.00000000,0.85231503,0.52302877,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.641,220.093,-5.000],[0.00000000,0.85231503,0.52302877,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[185.615,221.743,-5.000],[0.00000000,0.85195513,0.52361480,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[185.595,222.886,-5.000],[0.00000000,0.85170530,0.52402108,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[185.585,223.392,-4.684],[0.00000000,0.85159483,0.52420058,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[185.555,225.041,-3.653],[0.00000000,0.85135617,0.52458810,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[185.522,226.690,-2.622],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[185.438,230.885,0.000],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.438,230.885,5.000],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.438,230.885,15.000],[0.00000000,0.85111733,0.52497551,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_643()
    MoveL [[135.240,233.261,5.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.240,233.261,0.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.488,234.244,-1.827],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.735,235.226,-3.653],[0.00000000,0.40791103,0.91302168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.724,235.999,-5.000],[0.00000000,0.41196544,0.91119947,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[127.007,236.274,-5.000],[0.00000000,0.41340762,0.91054607,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[125.079,237.015,-5.000],[0.00000000,0.41340762,0.91054607,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.423,238.805,-5.000],[0.00000000,0.42420695,0.90556528,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.857,240.813,-5.000],[0.00000000,0.43494628,0.90045640,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[115.814,240.833,-5.000],[0.00000000,0.43494628,0.90045640,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[111.204,242.861,-5.000],[0.00000000,0.44539313,0.89533511,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.694,245.101,-5.000],[0.00000000,0.45577969,0.89009262,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.569,246.156,-5.000],[0.00000000,0.45577969,0.89009262,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[104.266,246.307,-5.000],[0.00000000,0.45596683,0.88999677,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[102.080,247.393,-3.474],[0.00000000,0.45731624,0.88930414,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.599,248.646,-1.737],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.118,249.900,0.000],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.118,249.900,5.000],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.118,249.900,15.000],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_644()
    MoveL [[137.220,238.809,5.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.220,238.809,0.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.467,239.792,-1.827],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.715,240.774,-3.653],[0.00000000,0.40791173,0.91302137,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.703,241.547,-5.000],[0.00000000,0.41196664,0.91119893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[128.987,241.822,-5.000],[0.00000000,0.41340900,0.91054544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[127.191,242.513,-5.000],[0.00000000,0.41340900,0.91054544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[122.667,244.251,-5.000],[0.00000000,0.42420845,0.90556457,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.231,246.203,-5.000],[0.00000000,0.43494790,0.90045562,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[117.352,246.590,-5.000],[0.00000000,0.43494790,0.90045562,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[115.539,247.387,-3.762],[0.00000000,0.43494790,0.90045562,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.702,248.195,-2.508],[0.00000000,0.44039207,0.89780556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.886,249.048,-1.254],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.069,249.900,0.000],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[110.069,249.900,5.000],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[110.069,249.900,15.000],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_645()
    MoveL [[0.100,177.398,5.000],[0.00000000,0.53761271,0.84319189,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,177.398,0.000],[0.00000000,0.53761271,0.84319189,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.985,176.725,-0.694],[0.00000000,0.53761271,0.84319189,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[1.869,176.053,-1.389],[0.00000000,0.53671179,0.84376564,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[2.757,175.385,-2.083],[0.00000000,0.53581026,0.84433842,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[3.942,174.493,-3.010],[0.00000000,0.53581026,0.84433842,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[6.014,172.932,-4.632],[0.00000000,0.53923624,0.84215455,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[6.479,172.570,-5.000],[0.00000000,0.54001345,0.84165639,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[8.061,171.338,-5.000],[0.00000000,0.54265332,0.83995677,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[8.378,171.091,-5.000],[0.00000000,0.54265332,0.83995677,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[10.742,169.250,-5.000],[0.00000000,0.54527250,0.83825885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.083,167.379,-5.000],[0.00000000,0.54788637,0.83655276,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[13.766,166.833,-5.000],[0.00000000,0.54788637,0.83655276,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[14.366,166.354,-5.000],[0.00000000,0.54817279,0.83636511,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[16.049,165.009,-3.653],[0.00000000,0.54897655,0.83583775,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.323,163.172,-1.827],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.597,161.336,0.000],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.597,161.336,5.000],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.597,161.336,15.000],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_646()
    MoveL [[0.100,184.616,5.000],[0.00000000,0.53274782,0.84627404,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,184.616,0.000],[0.00000000,0.53274782,0.84627404,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.893,184.028,-0.617],[0.00000000,0.53274782,0.84627404,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[1.685,183.440,-1.234],[0.00000000,0.52961292,0.84823945,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[2.487,182.864,-1.851],[0.00000000,0.52647076,0.85019323,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[3.525,182.118,-2.650],[0.00000000,0.52647076,0.85019323,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[5.365,180.795,-4.066],[0.00000000,0.53114541,0.84728068,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[6.558,179.896,-5.000],[0.00000000,0.53421835,0.84534653,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[7.175,179.431,-5.000],[0.00000000,0.53580394,0.84434243,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[7.482,179.201,-5.000],[0.00000000,0.53580394,0.84434243,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[9.598,177.607,-5.000],[0.00000000,0.53923173,0.84215743,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.689,175.979,-5.000],[0.00000000,0.54265061,0.83995852,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[11.995,175.740,-5.000],[0.00000000,0.54265061,0.83995852,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[14.392,173.873,-5.000],[0.00000000,0.54527051,0.83826015,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.766,171.977,-5.000],[0.00000000,0.54788509,0.83655360,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[17.468,171.416,-5.000],[0.00000000,0.54788509,0.83655360,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[18.067,170.937,-5.000],[0.00000000,0.54817168,0.83636584,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[19.751,169.591,-3.653],[0.00000000,0.54897591,0.83583817,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.024,167.755,-1.827],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.298,165.919,0.000],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.298,165.919,5.000],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.298,165.919,15.000],[0.00000000,0.55006580,0.83512132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_647()
    MoveL [[95.718,112.458,5.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.718,112.458,0.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[98.455,113.483,-1.827],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.192,114.508,-3.653],[0.00000000,0.06390904,0.99795573,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.211,115.261,-5.000],[0.00000000,0.06419563,0.99793733,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[103.930,115.529,-5.000],[0.00000000,0.06429771,0.99793076,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[105.101,115.965,-5.000],[0.00000000,0.06429771,0.99793076,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[108.459,117.217,-5.000],[0.00000000,0.06517096,0.99787411,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.822,118.457,-5.000],[0.00000000,0.06604415,0.99781670,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[112.097,118.559,-5.000],[0.00000000,0.06604415,0.99781670,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[115.185,119.697,-5.000],[0.00000000,0.06707389,0.99774801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.277,120.823,-5.000],[0.00000000,0.06810356,0.99767826,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[118.552,120.923,-5.000],[0.00000000,0.06810356,0.99767826,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[121.369,121.949,-5.000],[0.00000000,0.06933596,0.99759337,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.191,122.961,-5.000],[0.00000000,0.07056825,0.99750695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[124.466,123.059,-5.000],[0.00000000,0.07056825,0.99750695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[127.013,123.972,-5.000],[0.00000000,0.07206960,0.99739961,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.565,124.870,-5.000],[0.00000000,0.07357077,0.99729000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[129.840,124.967,-5.000],[0.00000000,0.07357077,0.99729000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[132.117,125.767,-5.000],[0.00000000,0.07543972,0.99715036,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.399,126.551,-5.000],[0.00000000,0.07730840,0.99700723,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[134.674,126.645,-5.000],[0.00000000,0.07730840,0.99700723,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[136.682,127.335,-5.000],[0.00000000,0.07969853,0.99681901,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.667,127.995,-5.000],[0.00000000,0.08205260,0.99662800,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[138.697,128.005,-4.980],[0.00000000,0.08208820,0.99662507,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[140.712,128.675,-3.653],[0.00000000,0.08355060,0.99650354,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.730,129.334,-2.326],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.269,130.487,0.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.269,130.487,5.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.269,130.487,15.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_648()
    MoveL [[97.784,106.942,5.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.784,106.942,0.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.521,107.967,-1.827],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.258,108.992,-3.653],[0.00000000,0.06390901,0.99795573,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.277,109.744,-5.000],[0.00000000,0.06419557,0.99793734,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[105.996,110.013,-5.000],[0.00000000,0.06429764,0.99793077,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[107.159,110.446,-5.000],[0.00000000,0.06429764,0.99793077,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[110.507,111.694,-5.000],[0.00000000,0.06517086,0.99787412,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.860,112.930,-5.000],[0.00000000,0.06604403,0.99781671,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[114.137,113.032,-5.000],[0.00000000,0.06604403,0.99781671,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[117.212,114.166,-5.000],[0.00000000,0.06707373,0.99774802,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.292,115.288,-5.000],[0.00000000,0.06810335,0.99767827,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[120.570,115.389,-5.000],[0.00000000,0.06810335,0.99767827,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[123.371,116.409,-5.000],[0.00000000,0.06933568,0.99759339,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.178,117.415,-5.000],[0.00000000,0.07056790,0.99750698,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[126.457,117.515,-5.000],[0.00000000,0.07056790,0.99750698,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[128.985,118.421,-5.000],[0.00000000,0.07206908,0.99739964,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.518,119.312,-5.000],[0.00000000,0.07357011,0.99729005,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[131.798,119.411,-5.000],[0.00000000,0.07357011,0.99729005,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[134.051,120.204,-5.000],[0.00000000,0.07543872,0.99715044,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.311,120.979,-5.000],[0.00000000,0.07730707,0.99700733,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[136.592,121.076,-5.000],[0.00000000,0.07730707,0.99700733,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[138.570,121.755,-5.000],[0.00000000,0.07969640,0.99681918,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.493,122.395,-5.000],[0.00000000,0.08201219,0.99663133,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[140.554,122.415,-4.960],[0.00000000,0.08208528,0.99662531,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[142.538,123.075,-3.653],[0.00000000,0.08354913,0.99650366,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.526,123.723,-2.346],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.095,124.887,0.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.095,124.887,5.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.095,124.887,15.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_649()
    MoveL [[103.595,45.782,5.000],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.595,45.782,0.000],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.259,43.379,-1.827],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.922,40.976,-3.653],[0.00000000,0.66507928,0.74677275,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.133,39.194,-5.000],[0.00000000,0.66628000,0.74570166,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[108.564,38.559,-5.000],[0.00000000,0.66670727,0.74531967,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[109.548,37.110,-5.000],[0.00000000,0.66670727,0.74531967,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[112.174,33.244,-5.000],[0.00000000,0.66963818,0.74268749,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.739,29.337,-5.000],[0.00000000,0.67255871,0.74004377,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[114.915,29.069,-5.000],[0.00000000,0.67255871,0.74004377,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[117.656,24.894,-5.000],[0.00000000,0.67511296,0.73771437,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.339,20.682,-5.000],[0.00000000,0.67765915,0.73537614,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[120.513,20.410,-5.000],[0.00000000,0.67765915,0.73537614,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[123.369,15.926,-5.000],[0.00000000,0.67990395,0.73330118,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.170,11.407,-5.000],[0.00000000,0.68214239,0.73121937,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.772,8.822,-5.000],[0.00000000,0.68214239,0.73121937,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[128.177,8.169,-5.000],[0.00000000,0.68241109,0.73096861,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.312,6.338,-3.653],[0.00000000,0.68316496,0.73026408,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.838,3.845,-1.827],[0.00000000,0.68418620,0.72930737,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.364,1.353,0.000],[0.00000000,0.68418620,0.72930737,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.364,1.353,5.000],[0.00000000,0.68418620,0.72930737,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.364,1.353,15.000],[0.00000000,0.68418620,0.72930737,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_650()
    MoveL [[98.752,42.430,5.000],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[98.752,42.430,0.000],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.415,40.027,-1.827],[0.00000000,0.66344813,0.74822228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.078,37.624,-3.653],[0.00000000,0.66507987,0.74677223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.289,35.841,-5.000],[0.00000000,0.66628102,0.74570075,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[103.720,35.206,-5.000],[0.00000000,0.66670844,0.74531863,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[104.677,33.799,-5.000],[0.00000000,0.66670844,0.74531863,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[107.275,29.974,-5.000],[0.00000000,0.66963916,0.74268661,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.813,26.109,-5.000],[0.00000000,0.67255948,0.74004307,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[109.992,25.835,-5.000],[0.00000000,0.67255948,0.74004307,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[112.709,21.697,-5.000],[0.00000000,0.67511362,0.73771377,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.369,17.521,-5.000],[0.00000000,0.67765968,0.73537566,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[115.545,17.245,-5.000],[0.00000000,0.67765968,0.73537566,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[118.380,12.792,-5.000],[0.00000000,0.67990440,0.73330076,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.161,8.306,-5.000],[0.00000000,0.68214276,0.73121902,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[122.044,6.883,-5.000],[0.00000000,0.68214276,0.73121902,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[123.303,4.852,-3.506],[0.00000000,0.68214276,0.73121902,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.288,3.262,-2.338],[0.00000000,0.68061236,0.73264372,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.286,1.681,-1.169],[0.00000000,0.67907898,0.73406522,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.285,0.100,0.000],[0.00000000,0.67907898,0.73406522,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.285,0.100,5.000],[0.00000000,0.67907898,0.73406522,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.285,0.100,15.000],[0.00000000,0.67907898,0.73406522,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_651()
    MoveL [[138.733,0.100,5.000],[0.00000000,0.84336587,0.53733975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.733,0.100,0.000],[0.00000000,0.84336587,0.53733975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.625,2.296,-1.374],[0.00000000,0.84336587,0.53733975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.517,4.492,-2.748],[0.00000000,0.84398979,0.53635924,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.419,6.688,-4.122],[0.00000000,0.84461257,0.53537800,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[138.370,7.778,-4.804],[0.00000000,0.84461257,0.53537800,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[138.356,8.091,-5.000],[0.00000000,0.84469073,0.53525467,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[138.224,11.064,-5.000],[0.00000000,0.84543121,0.53408432,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.097,14.350,-5.000],[0.00000000,0.84624788,0.53278939,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[138.084,14.687,-5.000],[0.00000000,0.84624788,0.53278939,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.945,18.311,-5.000],[0.00000000,0.84692509,0.53171223,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.824,21.935,-5.000],[0.00000000,0.84760093,0.53063420,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.812,22.271,-5.000],[0.00000000,0.84760093,0.53063420,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.680,26.232,-5.000],[0.00000000,0.84817041,0.52972346,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.565,30.193,-5.000],[0.00000000,0.84873892,0.52881211,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.555,30.529,-5.000],[0.00000000,0.84873892,0.52881211,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[137.430,34.827,-5.000],[0.00000000,0.84922445,0.52803203,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.321,39.125,-5.000],[0.00000000,0.84970927,0.52725151,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.269,41.173,-5.000],[0.00000000,0.84970927,0.52725151,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[137.249,41.941,-5.000],[0.00000000,0.84976623,0.52715971,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[137.195,44.095,-3.653],[0.00000000,0.84992607,0.52690196,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.125,47.017,-1.827],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.056,49.938,0.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.056,49.938,5.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.056,49.938,15.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_652()
    MoveL [[132.836,0.100,5.000],[0.00000000,0.84334557,0.53737161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.836,0.100,0.000],[0.00000000,0.84334557,0.53737161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.734,2.154,-1.285],[0.00000000,0.84334557,0.53737161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.633,4.208,-2.571],[0.00000000,0.84397952,0.53637540,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.541,6.263,-3.856],[0.00000000,0.84461229,0.53537844,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[132.486,7.514,-4.639],[0.00000000,0.84461229,0.53537844,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[132.460,8.091,-5.000],[0.00000000,0.84475535,0.53515269,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[132.338,10.820,-5.000],[0.00000000,0.84543100,0.53408466,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.211,14.127,-5.000],[0.00000000,0.84624772,0.53278963,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[132.198,14.460,-5.000],[0.00000000,0.84624772,0.53278963,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[132.058,18.100,-5.000],[0.00000000,0.84692497,0.53171242,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.936,21.740,-5.000],[0.00000000,0.84760084,0.53063435,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[131.925,22.074,-5.000],[0.00000000,0.84760084,0.53063435,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[131.792,26.048,-5.000],[0.00000000,0.84817034,0.52972358,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.677,30.023,-5.000],[0.00000000,0.84873886,0.52881220,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[131.667,30.358,-5.000],[0.00000000,0.84873886,0.52881220,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[131.542,34.667,-5.000],[0.00000000,0.84922441,0.52803211,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.432,38.976,-5.000],[0.00000000,0.84970924,0.52725156,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.380,41.033,-5.000],[0.00000000,0.84970924,0.52725156,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[131.360,41.801,-5.000],[0.00000000,0.84976620,0.52715976,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[131.305,43.955,-3.653],[0.00000000,0.84992606,0.52690198,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.236,46.877,-1.827],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.167,49.798,0.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.167,49.798,5.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.167,49.798,15.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_653()
    MoveL [[249.153,26.654,5.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.153,26.654,0.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[248.131,29.392,-1.827],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.109,32.130,-3.653],[0.00000000,0.75410107,0.65675839,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.394,34.163,-5.000],[0.00000000,0.75639895,0.65411056,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.140,34.887,-5.000],[0.00000000,0.75721519,0.65316549,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[245.932,35.478,-5.000],[0.00000000,0.75721519,0.65316549,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[244.754,38.826,-5.000],[0.00000000,0.76283601,0.64659201,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.693,42.213,-5.000],[0.00000000,0.76839976,0.63997016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[243.622,42.440,-5.000],[0.00000000,0.76839976,0.63997016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[242.490,46.054,-5.000],[0.00000000,0.77327693,0.63406844,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.469,49.701,-5.000],[0.00000000,0.77810877,0.62812956,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[241.404,49.933,-5.000],[0.00000000,0.77810877,0.62812956,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[240.318,53.813,-5.000],[0.00000000,0.78237005,0.62281386,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.338,57.720,-5.000],[0.00000000,0.78659502,0.61746925,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[239.278,57.956,-5.000],[0.00000000,0.78659502,0.61746925,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[238.239,62.100,-5.000],[0.00000000,0.79034263,0.61266511,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.301,66.267,-5.000],[0.00000000,0.79406089,0.60783822,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[236.897,68.063,-5.000],[0.00000000,0.79406089,0.60783822,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.729,68.812,-5.000],[0.00000000,0.79450906,0.60725230,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[236.256,70.914,-3.653],[0.00000000,0.79576498,0.60560557,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.646,73.773,-1.827],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.036,76.631,0.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.036,76.631,5.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.036,76.631,15.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_654()
    MoveL [[243.634,24.594,5.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.634,24.594,0.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.613,27.332,-1.827],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.591,30.070,-3.653],[0.00000000,0.75409817,0.65676172,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.876,32.103,-5.000],[0.00000000,0.75639394,0.65411636,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[240.621,32.827,-5.000],[0.00000000,0.75720943,0.65317217,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[240.377,33.521,-5.000],[0.00000000,0.75720943,0.65317217,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[239.163,36.971,-5.000],[0.00000000,0.76283116,0.64659773,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.070,40.462,-5.000],[0.00000000,0.76839580,0.63997491,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[238.002,40.677,-5.000],[0.00000000,0.76839580,0.63997491,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[236.841,44.382,-5.000],[0.00000000,0.77327357,0.63407254,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.794,48.121,-5.000],[0.00000000,0.77810601,0.62813298,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[235.732,48.343,-5.000],[0.00000000,0.77810601,0.62813298,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[234.623,52.304,-5.000],[0.00000000,0.78236770,0.62281682,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.623,56.294,-5.000],[0.00000000,0.78659307,0.61747174,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[233.566,56.521,-5.000],[0.00000000,0.78659307,0.61747174,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[232.508,60.738,-5.000],[0.00000000,0.79034095,0.61266727,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.554,64.980,-5.000],[0.00000000,0.79405949,0.60784005,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[231.136,66.834,-5.000],[0.00000000,0.79405949,0.60784005,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[230.968,67.583,-5.000],[0.00000000,0.79450785,0.60725389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[230.494,69.686,-3.653],[0.00000000,0.79576428,0.60560648,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.885,72.544,-1.827],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.275,75.402,0.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.275,75.402,5.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.275,75.402,15.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_655()
    MoveL [[210.679,157.370,5.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.679,157.370,0.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.483,160.286,-1.827],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.286,163.202,-3.653],[0.00000000,0.83873239,0.54454383,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.145,165.353,-5.000],[0.00000000,0.83889537,0.54429271,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[210.095,166.119,-5.000],[0.00000000,0.83895341,0.54420326,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[210.058,166.681,-5.000],[0.00000000,0.83895341,0.54420326,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[209.829,170.160,-5.000],[0.00000000,0.83936188,0.54357302,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.611,173.640,-5.000],[0.00000000,0.83976989,0.54294248,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[209.600,173.823,-5.000],[0.00000000,0.83976989,0.54294248,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[209.371,177.485,-5.000],[0.00000000,0.84013856,0.54237183,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.151,181.149,-5.000],[0.00000000,0.84050684,0.54180093,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[209.085,182.260,-5.000],[0.00000000,0.84050684,0.54180093,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[209.039,183.026,-5.000],[0.00000000,0.84055180,0.54173118,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.910,185.178,-3.653],[0.00000000,0.84067799,0.54153534,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.739,188.095,-1.827],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.568,191.013,0.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.568,191.013,5.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.568,191.013,15.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_656()
    MoveL [[216.556,157.766,5.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.556,157.766,0.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.360,160.682,-1.827],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.164,163.598,-3.653],[0.00000000,0.83873241,0.54454380,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.023,165.748,-5.000],[0.00000000,0.83889540,0.54429267,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.972,166.514,-5.000],[0.00000000,0.83895344,0.54420321,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[215.936,167.068,-5.000],[0.00000000,0.83895344,0.54420321,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[215.708,170.537,-5.000],[0.00000000,0.83936191,0.54357298,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.491,174.008,-5.000],[0.00000000,0.83976991,0.54294245,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[215.479,174.191,-5.000],[0.00000000,0.83976991,0.54294245,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[215.250,177.846,-5.000],[0.00000000,0.84013858,0.54237180,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.031,181.500,-5.000],[0.00000000,0.84050686,0.54180090,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[214.965,182.605,-5.000],[0.00000000,0.84050686,0.54180090,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.919,183.371,-5.000],[0.00000000,0.84055181,0.54173116,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.790,185.522,-3.653],[0.00000000,0.84067799,0.54153533,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.619,188.440,-1.827],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.448,191.357,0.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.448,191.357,5.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.448,191.357,15.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_657()
    MoveL [[143.435,178.914,5.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.435,178.914,0.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.092,181.666,-1.914],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.872,184.167,-3.653],[0.00000000,0.72197536,0.69191876,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.970,186.124,-5.000],[0.00000000,0.72492497,0.68882784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[139.707,186.693,-5.000],[0.00000000,0.72578111,0.68792570,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[138.542,189.220,-5.000],[0.00000000,0.73244500,0.68082621,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.477,191.790,-5.000],[0.00000000,0.73903944,0.67366216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[137.381,192.022,-5.000],[0.00000000,0.73903944,0.67366216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[136.220,194.823,-5.000],[0.00000000,0.74461588,0.66749321,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.152,197.662,-5.000],[0.00000000,0.75014083,0.66127810,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[135.063,197.898,-5.000],[0.00000000,0.75014083,0.66127810,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[133.907,200.973,-5.000],[0.00000000,0.75486258,0.65588299,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.839,204.080,-5.000],[0.00000000,0.75954552,0.65045416,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[132.756,204.321,-5.000],[0.00000000,0.75954552,0.65045416,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[131.606,207.668,-5.000],[0.00000000,0.76358647,0.64570559,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.539,211.043,-5.000],[0.00000000,0.76759773,0.64093192,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[130.199,212.119,-5.000],[0.00000000,0.76759773,0.64093192,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.968,212.851,-5.000],[0.00000000,0.76807215,0.64036331,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.318,214.906,-3.653],[0.00000000,0.76940184,0.63876507,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.469,217.702,-1.827],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.620,220.499,0.000],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.620,220.499,5.000],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.620,220.499,15.000],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_658()
    MoveL [[138.141,176.330,5.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.141,176.330,0.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[136.853,178.971,-1.836],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.578,181.583,-3.653],[0.00000000,0.72196863,0.69192578,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.676,183.540,-5.000],[0.00000000,0.72478712,0.68897288,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[134.361,184.223,-5.000],[0.00000000,0.72576773,0.68793982,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.144,186.863,-5.000],[0.00000000,0.73243424,0.68083778,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.031,189.548,-5.000],[0.00000000,0.73903125,0.67367115,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[131.942,189.762,-5.000],[0.00000000,0.73903125,0.67367115,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[130.740,192.662,-5.000],[0.00000000,0.74460922,0.66750064,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.635,195.599,-5.000],[0.00000000,0.75013568,0.66128395,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[129.551,195.822,-5.000],[0.00000000,0.75013568,0.66128395,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[128.363,198.982,-5.000],[0.00000000,0.75485834,0.65588786,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.266,202.174,-5.000],[0.00000000,0.75954219,0.65045805,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[127.187,202.403,-5.000],[0.00000000,0.75954219,0.65045805,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[126.011,205.825,-5.000],[0.00000000,0.76358370,0.64570886,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.920,209.275,-5.000],[0.00000000,0.76759552,0.64093457,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[124.562,210.407,-5.000],[0.00000000,0.76759552,0.64093457,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[124.331,211.139,-5.000],[0.00000000,0.76807024,0.64036561,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[123.682,213.194,-3.653],[0.00000000,0.76940074,0.63876639,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.833,215.991,-1.827],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.983,218.787,0.000],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.983,218.787,5.000],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.983,218.787,15.000],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_659()
    MoveL [[127.493,214.843,5.000],[0.00000000,0.97867641,0.20540812,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.493,214.843,0.000],[0.00000000,0.97867641,0.20540812,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.373,210.918,-3.133],[0.00000000,0.97867641,0.20540812,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[123.856,210.267,-3.653],[0.00000000,0.97727063,0.21199557,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[123.356,209.603,-4.173],[0.00000000,0.97582051,0.21857340,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[122.857,208.938,-4.693],[0.00000000,0.97304680,0.23060771,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[122.581,208.531,-5.000],[0.00000000,0.97133572,0.23771186,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[122.390,208.250,-5.000],[0.00000000,0.97012469,0.24260685,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[122.356,208.199,-5.000],[0.00000000,0.97012469,0.24260685,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[121.856,207.461,-5.000],[0.00000000,0.96738487,0.25331111,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[121.389,206.701,-5.000],[0.00000000,0.96452694,0.26398445,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[121.357,206.648,-5.000],[0.00000000,0.96452694,0.26398445,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[120.858,205.836,-5.000],[0.00000000,0.96186435,0.27352690,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[120.391,205.004,-5.000],[0.00000000,0.95910736,0.28304252,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[120.360,204.949,-5.000],[0.00000000,0.95910736,0.28304252,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[119.863,204.063,-5.000],[0.00000000,0.95654850,0.29157325,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[119.397,203.160,-5.000],[0.00000000,0.95391377,0.30008085,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[119.368,203.103,-5.000],[0.00000000,0.95391377,0.30008085,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[118.874,202.144,-5.000],[0.00000000,0.95147329,0.30773133,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[118.410,201.168,-5.000],[0.00000000,0.94897146,0.31536197,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[118.383,201.111,-5.000],[0.00000000,0.94897146,0.31536197,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[117.892,200.078,-5.000],[0.00000000,0.94665592,0.32224613,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[117.431,199.031,-5.000],[0.00000000,0.94429045,0.32911328,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[117.405,198.972,-5.000],[0.00000000,0.94429045,0.32911328,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[116.919,197.866,-5.000],[0.00000000,0.94210103,0.33532918,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[116.462,196.748,-5.000],[0.00000000,0.93987069,0.34153051,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[116.437,196.688,-5.000],[0.00000000,0.93987069,0.34153051,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[115.955,195.510,-5.000],[0.00000000,0.93682789,0.34979065,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[115.515,194.316,-5.000],[0.00000000,0.93371250,0.35802369,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[115.007,192.937,-5.000],[0.00000000,0.93371250,0.35802369,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[114.804,192.387,-5.000],[0.00000000,0.93331085,0.35906945,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[114.059,190.365,-3.653],[0.00000000,0.93182571,0.36290610,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.166,187.773,-1.940],[0.00000000,0.92991339,0.36777857,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.154,184.839,0.000],[0.00000000,0.92991339,0.36777857,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.154,184.839,5.000],[0.00000000,0.92991339,0.36777857,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.154,184.839,15.000],[0.00000000,0.92991339,0.36777857,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
