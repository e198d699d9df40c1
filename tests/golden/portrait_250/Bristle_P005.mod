MODULE Bristle_P005
  ! bristle painting program Bristle: module 6 of 6: part 5, strokes 589..708; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part005()
    ! stroke 589: source stroke 150, grey50
    IF nLastStroke < 589 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[104.268,78.002,15.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.8126,39.3844,9.5440,0.0000,41.0715,-73.9514],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_589;
      nLastStroke := 589;
    ENDIF
    ! stroke 590: source stroke 144, grey50
    IF nLastStroke < 590 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        GoEntry [[68.688,179.972,15.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.9796,23.4167,35.0411,0.0000,31.5421,-36.8839],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_594;
      nLastStroke := 594;
    ENDIF
    ! stroke 595: source stroke 179, grey50
    IF nLastStroke < 595 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[62.798,180.066,15.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.0023,23.5742,34.8058,0.0000,31.6200,-37.9065],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_595;
      nLastStroke := 595;
    ENDIF
    ! stroke 596: source stroke 199, grey50
    IF nLastStroke < 596 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        GoEntry [[87.182,183.930,15.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.8231,22.3520,36.6219,0.0000,31.0261,-43.5282],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_606;
      nLastStroke := 606;
    ENDIF
    ! stroke 607: source stroke 213, grey10
    IF nLastStroke < 607 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[81.362,183.020,15.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.8385,22.6169,36.2303,0.0000,31.1528,-44.5436],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_607;
      nLastStroke := 607;
    ENDIF
    ! stroke 608: source stroke 185, grey10
    IF nLastStroke < 608 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[144.667,66.522,15.000],[0.00000000,0.06264495,0.99803588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.5977,41.3726,6.1832,0.0000,42.4442,-80.2190],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_608;
      nLastStroke := 608;
    ENDIF
    ! stroke 609: source stroke 185, grey10
    IF nLastStroke < 609 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[2.8355,42.3659,4.4922,0.0000,43.1419,-79.9812],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_609;
      nLastStroke := 609;
    ENDIF
    ! stroke 610: source stroke 170, grey70
    IF nLastStroke < 610 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[11.8099,28.0434,27.9753,0.0000,33.9813,-16.6019],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_610;
      nLastStroke := 610;
    ENDIF
    ! stroke 611: source stroke 170, grey70
    IF nLastStroke < 611 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[191.516,153.650,15.000],[0.00000000,0.51195472,0.85901243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.8711,27.8669,28.2503,0.0000,33.8828,-17.5406],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        GoEntry [[115.793,242.670,15.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.0492,12.2836,50.5771,0.0000,27.1393,42.2235],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_618;
      nLastStroke := 618;
    ENDIF
    ! stroke 619: source stroke 238, grey50
    IF nLastStroke < 619 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[113.981,248.275,15.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.5065,11.3236,51.8029,0.0000,26.8736,41.7662],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        GoEntry [[204.189,81.645,15.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.7186,39.9506,8.5904,0.0000,41.4591,-59.3596],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_631;
      nLastStroke := 631;
    ENDIF
    ! stroke 632: source stroke 217, grey50
    IF nLastStroke < 632 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[208.549,85.607,15.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.3990,39.4232,9.4789,0.0000,41.0980,-58.6791],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[201.160,198.859,15.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.1927,21.1091,38.4439,0.0000,30.4470,-12.0021],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_637;
      nLastStroke := 637;
    ENDIF
    ! stroke 638: source stroke 187, grey50
    IF nLastStroke < 638 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[195.271,199.026,15.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.1420,20.8579,38.8091,0.0000,30.3330,-13.0529],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_638;
      nLastStroke := 638;
    ENDIF
    ! stroke 639: source stroke 209, grey70
    IF nLastStroke < 639 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[11.2991,29.7670,25.2679,0.0000,34.9651,-34.8967],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_639;
      nLastStroke := 639;
    ENDIF
    ! stroke 640: source stroke 209, grey70
    IF nLastStroke < 640 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[190.823,140.724,15.000],[0.00000000,0.37302190,0.92782254,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.3820,29.8918,25.0704,0.0000,35.0378,-35.8138],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_640;
      nLastStroke := 640;
    ENDIF
    ! stroke 641: source stroke 191, grey70
    IF nLastStroke < 641 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[191.876,189.783,15.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.1655,22.1939,36.8550,0.0000,30.9511,-16.1953],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_641;
      nLastStroke := 641;
    ENDIF
    ! stroke 642: source stroke 191, grey70
    IF nLastStroke < 642 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[185.985,189.727,15.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.1200,22.0112,37.1240,0.0000,30.8648,-17.2408],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-21.1646,26.7846,29.9279,0.0000,33.2876,-101.7543],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_645;
      nLastStroke := 645;
    ENDIF
    ! stroke 646: source stroke 230, grey30
    IF nLastStroke < 646 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[0.100,184.616,15.000],[0.00000000,0.07628719,0.99708589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.6048,25.7065,31.5826,0.0000,32.7108,-102.8545],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[103.595,45.782,15.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.6980,45.1255,-0.2449,0.0000,45.1194,-65.2035],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_649;
      nLastStroke := 649;
    ENDIF
    ! stroke 650: source stroke 164, grey30
    IF nLastStroke < 650 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[98.752,42.430,15.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.2832,45.7960,-1.4040,0.0000,45.6080,-65.7886],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_650;
      nLastStroke := 650;
    ENDIF
    ! stroke 651: source stroke 168, grey30
    IF nLastStroke < 651 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.5008,16.9520,44.3441,0.0000,28.7039,11.1618],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_659;
      nLastStroke := 659;
    ENDIF
    ! stroke 660: source stroke 211, grey50
    IF nLastStroke < 660 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[122.881,218.508,15.000],[0.00000000,0.76973938,0.63835828,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.4313,16.3440,45.1803,0.0000,28.4756,10.2297],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_660;
      nLastStroke := 660;
    ENDIF
    ! stroke 661: source stroke 212, grey50
    IF nLastStroke < 661 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[188.860,241.989,15.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.9017,13.7060,48.7249,0.0000,27.5691,-18.1124],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_661;
      nLastStroke := 661;
    ENDIF
    ! stroke 662: source stroke 212, grey50
    IF nLastStroke < 662 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[194.735,242.420,15.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.1485,13.8854,48.4882,0.0000,27.6263,-16.8656],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_662;
      nLastStroke := 662;
    ENDIF
    ! stroke 663: source stroke 229, grey50
    IF nLastStroke < 663 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[215.464,210.886,15.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.3750,19.8634,40.2441,0.0000,29.8925,-18.7993],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_663;
      nLastStroke := 663;
    ENDIF
    ! stroke 664: source stroke 229, grey50
    IF nLastStroke < 664 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[209.636,210.030,15.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.2714,19.7224,40.4462,0.0000,29.8314,-19.9029],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_664;
      nLastStroke := 664;
    ENDIF
    ! stroke 665: source stroke 233, grey50
    IF nLastStroke < 665 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[199.669,152.432,15.000],[0.00000000,0.55292018,0.83323422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.1248,28.3199,27.5435,0.0000,34.1366,-10.7400],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_665;
      nLastStroke := 665;
    ENDIF
    ! stroke 666: source stroke 233, grey50
    IF nLastStroke < 666 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[11.3900,28.9154,26.6104,0.0000,34.4743,-11.4748],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_666;
      nLastStroke := 666;
    ENDIF
    ! stroke 667: source stroke 218, grey50
    IF nLastStroke < 667 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[238.356,129.377,15.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.0064,33.5221,19.2447,0.0000,37.2333,-25.7324],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_667;
      nLastStroke := 667;
    ENDIF
    ! stroke 668: source stroke 218, grey50
    IF nLastStroke < 668 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[240.317,134.932,15.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.5302,32.7485,20.4987,0.0000,36.7528,-25.2087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_668;
      nLastStroke := 668;
    ENDIF
    ! stroke 669: source stroke 183, grey50
    IF nLastStroke < 669 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[172.794,105.596,15.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.9095,35.1259,16.6243,0.0000,38.2498,-32.1559],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_669;
      nLastStroke := 669;
    ENDIF
    ! stroke 670: source stroke 183, grey50
    IF nLastStroke < 670 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[175.107,111.014,15.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[7.3401,34.2840,18.0033,0.0000,37.7128,-31.7253],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_670;
      nLastStroke := 670;
    ENDIF
    ! stroke 671: source stroke 172, grey50
    IF nLastStroke < 671 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[116.877,87.411,15.000],[0.00000000,0.53779574,0.84307517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.1278,37.7039,12.3584,0.0000,39.9378,-26.0604],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_671;
      nLastStroke := 671;
    ENDIF
    ! stroke 672: source stroke 172, grey50
    IF nLastStroke < 672 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-0.3107,37.7416,12.2955,0.0000,39.9629,-25.2433],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_672;
      nLastStroke := 672;
    ENDIF
    ! stroke 673: source stroke 180, grey50
    IF nLastStroke < 673 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[116.265,78.364,15.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.1869,39.2501,9.7699,0.0000,40.9800,-20.5627],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_673;
      nLastStroke := 673;
    ENDIF
    ! stroke 674: source stroke 180, grey50
    IF nLastStroke < 674 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[112.262,74.042,15.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.7129,40.0138,8.4838,0.0000,41.5025,-21.0888],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_674;
      nLastStroke := 674;
    ENDIF
    ! stroke 675: source stroke 162, grey50
    IF nLastStroke < 675 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[121.605,118.874,15.000],[0.00000000,0.80692456,0.59065451,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.5103,32.4696,20.9493,0.0000,36.5812,17.0827],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_675;
      nLastStroke := 675;
    ENDIF
    ! stroke 676: source stroke 162, grey50
    IF nLastStroke < 676 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[117.470,123.069,15.000],[0.00000000,0.98930456,0.14586461,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.1445,31.7958,22.0340,0.0000,36.1703,72.0808],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_676;
      nLastStroke := 676;
    ENDIF
    ! stroke 677: source stroke 224, grey70
    IF nLastStroke < 677 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.9431,28.2722,27.6180,0.0000,34.1097,91.4267],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_677;
      nLastStroke := 677;
    ENDIF
    ! stroke 678: source stroke 224, grey70
    IF nLastStroke < 678 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[151.943,150.965,15.000],[0.00000000,0.89448272,-0.44710251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[4.4141,27.4484,28.9009,0.0000,33.6507,147.5300],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_678;
      nLastStroke := 678;
    ENDIF
    ! stroke 679: source stroke 249, grey10
    IF nLastStroke < 679 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-19.8674,26.4274,30.4779,0.0000,33.0947,162.3276],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_679;
      nLastStroke := 679;
    ENDIF
    ! stroke 680: source stroke 249, grey10
    IF nLastStroke < 680 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[13.503,179.294,15.000],[0.00000000,0.69343311,-0.72052101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.1705,25.7578,31.5043,0.0000,32.7379,163.0245],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_680;
      nLastStroke := 680;
    ENDIF
    ! stroke 681: source stroke 222, grey10
    IF nLastStroke < 681 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[70.005,127.509,15.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.3986,31.7182,22.1586,0.0000,36.1233,158.6994],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_681;
      nLastStroke := 681;
    ENDIF
    ! stroke 682: source stroke 222, grey10
    IF nLastStroke < 682 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[74.469,131.351,15.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.8049,30.9983,23.3110,0.0000,35.6907,159.2931],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_682;
      nLastStroke := 682;
    ENDIF
    ! stroke 683: source stroke 181, grey10
    IF nLastStroke < 683 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[129.946,41.122,15.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.6175,45.9050,-1.5927,0.0000,45.6877,136.3611],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_683;
      nLastStroke := 683;
    ENDIF
    ! stroke 684: source stroke 181, grey10
    IF nLastStroke < 684 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[135.596,42.790,15.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.3276,45.6111,-1.0841,0.0000,45.4730,137.0711],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_684;
      nLastStroke := 684;
    ENDIF
    ! stroke 685: source stroke 186, grey30
    IF nLastStroke < 685 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.4443,49.0461,-7.0641,0.0000,48.0180,225.7348],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_685;
      nLastStroke := 685;
    ENDIF
    ! stroke 686: source stroke 186, grey30
    IF nLastStroke < 686 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[134.304,23.015,15.000],[0.00000000,0.38034013,-0.92484668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.1175,49.4123,-7.7060,0.0000,48.2937,226.4080],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_686;
      nLastStroke := 686;
    ENDIF
    ! stroke 687: source stroke 198, grey30
    IF nLastStroke < 687 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[116.475,71.265,15.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.1392,40.4783,7.6990,0.0000,41.8227,240.8803],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_687;
      nLastStroke := 687;
    ENDIF
    ! stroke 688: source stroke 198, grey30
    IF nLastStroke < 688 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[121.347,67.953,15.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.4845,41.0453,6.7388,0.0000,42.2160,241.5350],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_688;
      nLastStroke := 688;
    ENDIF
    ! stroke 689: source stroke 227, grey30
    IF nLastStroke < 689 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[111.227,53.587,15.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.7672,43.6417,2.3090,0.0000,44.0493,230.8934],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_689;
      nLastStroke := 689;
    ENDIF
    ! stroke 690: source stroke 227, grey30
    IF nLastStroke < 690 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[110.252,59.397,15.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.9171,42.6017,4.0895,0.0000,43.3087,230.7435],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_690;
      nLastStroke := 690;
    ENDIF
    ! stroke 691: source stroke 237, grey30
    IF nLastStroke < 691 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.4077,26.0621,31.0386,0.0000,32.8992,235.0935],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_691;
      nLastStroke := 691;
    ENDIF
    ! stroke 692: source stroke 237, grey30
    IF nLastStroke < 692 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[86.965,154.810,15.000],[0.00000000,0.24614312,-0.96923349,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.2877,26.9999,29.5955,0.0000,33.4047,235.2135],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_692;
      nLastStroke := 692;
    ENDIF
    ! stroke 693: source stroke 242, grey30
    IF nLastStroke < 693 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[202.078,212.228,15.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.9944,19.0456,41.4112,0.0000,29.5431,223.1333],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_693;
      nLastStroke := 693;
    ENDIF
    ! stroke 694: source stroke 242, grey30
    IF nLastStroke < 694 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[196.188,212.262,15.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.8962,18.8004,41.7589,0.0000,29.4407,222.0350],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_694;
      nLastStroke := 694;
    ENDIF
    ! stroke 695: source stroke 235, grey30
    IF nLastStroke < 695 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[207.798,125.780,15.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.4760,32.8174,20.3873,0.0000,36.7953,215.7438],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_695;
      nLastStroke := 695;
    ENDIF
    ! stroke 696: source stroke 235, grey30
    IF nLastStroke < 696 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[204.098,130.363,15.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.0784,31.9583,21.7728,0.0000,36.2689,215.3462],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_696;
      nLastStroke := 696;
    ENDIF
    ! stroke 697: source stroke 214, grey50
    IF nLastStroke < 697 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[4.0215,36.3249,14.6482,0.0000,39.0269,269.7170],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_697;
      nLastStroke := 697;
    ENDIF
    ! stroke 698: source stroke 214, grey50
    IF nLastStroke < 698 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[150.234,101.502,15.000],[0.00000000,0.49952181,-0.86630131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.6233,35.4593,16.0763,0.0000,38.4644,213.6866],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_698;
      nLastStroke := 698;
    ENDIF
    ! stroke 699: source stroke 225, grey50
    IF nLastStroke < 699 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[80.537,98.659,15.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.3218,36.2101,14.8380,0.0000,38.9518,141.7825],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_699;
      nLastStroke := 699;
    ENDIF
    ! stroke 700: source stroke 225, grey50
    IF nLastStroke < 700 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[83.508,103.745,15.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-5.9777,35.3139,16.3155,0.0000,38.3706,142.1266],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_700;
      nLastStroke := 700;
    ENDIF
    ! stroke 701: source stroke 228, grey30
    IF nLastStroke < 701 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.9349,31.3380,22.7680,0.0000,35.8940,64.8742],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_701;
      nLastStroke := 701;
    ENDIF
    ! stroke 702: source stroke 228, grey30
    IF nLastStroke < 702 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[80.805,134.356,15.000],[0.00000000,0.98742639,0.15807951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.8919,30.3846,24.2887,0.0000,35.3267,64.9172],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_702;
      nLastStroke := 702;
    ENDIF
    ! stroke 703: source stroke 207, grey30
    IF nLastStroke < 703 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[98.011,128.270,15.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.1525,31.0977,23.1523,0.0000,35.7500,75.7209],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_703;
      nLastStroke := 703;
    ENDIF
    ! stroke 704: source stroke 207, grey30
    IF nLastStroke < 704 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[99.801,133.882,15.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.9373,30.1710,24.6279,0.0000,35.2011,75.9362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_704;
      nLastStroke := 704;
    ENDIF
    ! stroke 705: source stroke 232, grey30
    IF nLastStroke < 705 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[151.479,115.141,15.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.9359,33.2264,19.7247,0.0000,37.0489,98.4631],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_705;
      nLastStroke := 705;
    ENDIF
    ! stroke 706: source stroke 232, grey30
    IF nLastStroke < 706 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[153.808,109.731,15.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[4.2217,34.1407,18.2372,0.0000,37.6221,98.7489],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_706;
      nLastStroke := 706;
    ENDIF
    ! stroke 707: source stroke 203, grey10
    IF nLastStroke < 707 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[-49.9936,35.9545,9.5942,0.0000,44.4513,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Wash;
      MoveAbsJ [[-68.0035,51.0005,9.3731,0.0000,29.6264,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dry;
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.4896,43.3887,2.7429,0.0000,43.8684,52.0488],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_707;
      nLastStroke := 707;
    ENDIF
    ! stroke 708: source stroke 203, grey10
    IF nLastStroke < 708 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[146.591,57.684,15.000],[0.00000000,0.93531813,0.35380784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.7946,42.9589,3.4790,0.0000,43.5621,51.3538],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_708;
      nLastStroke := 708;
    ENDIF
  ENDPROC
  PROC Stroke_589()
    MoveL [[104.268,78.002,6.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.268,78.002,5.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.268,78.002,0.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.257,82.254,-3.653],[0.00000000,0.16712356,0.98593596,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[99.229,83.374,-4.603],[0.00000000,0.17698766,0.98421307,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[98.812,83.853,-5.000],[0.00000000,0.18254989,0.98319659,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[98.236,84.515,-5.000],[0.00000000,0.19023486,0.98173861,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[97.279,85.677,-5.000],[0.00000000,0.20359905,0.97905435,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[96.359,86.859,-5.000],[0.00000000,0.21705904,0.97615848,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[95.474,88.062,-5.000],[0.00000000,0.23059251,0.97305041,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[94.626,89.286,-5.000],[0.00000000,0.24417624,0.96973087,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[93.815,90.531,-5.000],[0.00000000,0.25778628,0.96620196,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[93.040,91.795,-5.000],[0.00000000,0.27139821,0.96246715,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[92.301,93.080,-5.000],[0.00000000,0.28498736,0.95853127,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[91.600,94.385,-5.000],[0.00000000,0.29852910,0.95440053,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[90.936,95.709,-5.000],[0.00000000,0.31199905,0.95008241,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[90.309,97.054,-5.000],[0.00000000,0.32537335,0.94558563,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[89.718,98.417,-5.000],[0.00000000,0.33862893,0.94092000,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[89.165,99.800,-5.000],[0.00000000,0.35174369,0.93609635,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[88.876,100.587,-5.000],[0.00000000,0.35902065,0.93332962,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[88.650,101.202,-4.590],[0.00000000,0.36469670,0.93112637,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[88.171,102.623,-3.653],[0.00000000,0.37430564,0.92730539,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,0.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,5.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,6.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.382,108.188,15.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_590()
    MoveL [[82.259,98.292,6.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.259,98.292,5.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.259,98.292,0.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.595,102.846,-3.653],[0.00000000,0.64091738,0.76760987,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.287,104.559,-5.000],[0.00000000,0.65420150,0.75632030,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[77.211,104.658,-5.000],[0.00000000,0.65496683,0.75565763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[75.877,106.592,-5.000],[0.00000000,0.67266581,0.73994642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.594,108.649,-5.000],[0.00000000,0.68909525,0.72467077,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.363,110.830,-5.000],[0.00000000,0.70431071,0.70989184,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.184,113.135,-5.000],[0.00000000,0.71837819,0.69565277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.058,115.564,-5.000],[0.00000000,0.73136988,0.68198101,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.987,118.119,-5.000],[0.00000000,0.74336068,0.66889080,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.969,120.798,-5.000],[0.00000000,0.75442562,0.65638554,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.007,123.601,-5.000],[0.00000000,0.76463792,0.64446013,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[67.738,124.471,-5.000],[0.00000000,0.76678502,0.64190399,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[67.101,126.530,-3.653],[0.00000000,0.77183230,0.63582616,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,0.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,5.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,6.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.454,132.138,15.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_591()
    MoveL [[77.669,94.600,6.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.669,94.600,5.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.669,94.600,0.000],[0.00000000,0.63606553,0.77163505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.005,99.154,-3.653],[0.00000000,0.64091032,0.76761577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.697,100.866,-5.000],[0.00000000,0.65268515,0.75762926,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[72.443,101.199,-5.000],[0.00000000,0.65495333,0.75566933,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[70.951,103.362,-5.000],[0.00000000,0.67265349,0.73995763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.528,105.644,-5.000],[0.00000000,0.68908423,0.72468126,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.174,108.042,-5.000],[0.00000000,0.70430102,0.70990145,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.888,110.557,-5.000],[0.00000000,0.71836979,0.69566145,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.669,113.187,-5.000],[0.00000000,0.73136266,0.68198875,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.516,115.934,-5.000],[0.00000000,0.74335453,0.66889763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.429,118.797,-5.000],[0.00000000,0.75442042,0.65639152,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.407,121.776,-5.000],[0.00000000,0.76463354,0.64446533,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[62.086,122.812,-5.000],[0.00000000,0.76705350,0.64158314,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[61.449,124.870,-3.653],[0.00000000,0.77183031,0.63582858,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,0.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,5.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,6.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.802,130.479,15.000],[0.00000000,0.77413544,0.63302000,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_592()
    MoveL [[54.621,127.702,6.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.621,127.702,5.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.621,127.702,0.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.150,133.358,-3.653],[0.00000000,0.77981504,0.62600999,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.553,135.429,-5.000],[0.00000000,0.77723543,0.62920990,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.332,143.138,-5.000],[0.00000000,0.76751683,0.64102880,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.999,152.799,-5.000],[0.00000000,0.75078722,0.66054413,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.150,162.344,-5.000],[0.00000000,0.73379041,0.67937592,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.689,169.816,-5.000],[0.00000000,0.72359569,0.69022408,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.784,171.771,-3.653],[0.00000000,0.72090125,0.69303779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,0.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,5.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,6.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.197,177.013,15.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_593()
    MoveL [[60.322,129.185,6.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.322,129.185,5.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.322,129.185,0.000],[0.00000000,0.78386192,0.62093517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.850,134.842,-3.653],[0.00000000,0.77981520,0.62600979,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.254,136.912,-5.000],[0.00000000,0.77731100,0.62911653,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.948,144.915,-5.000],[0.00000000,0.76751731,0.64102822,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.516,154.863,-5.000],[0.00000000,0.75078802,0.66054322,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.555,164.684,-5.000],[0.00000000,0.73379151,0.67937473,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.972,172.423,-5.000],[0.00000000,0.72352251,0.69030079,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.066,174.379,-3.653],[0.00000000,0.72090188,0.69303714,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,0.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,5.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,6.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[41.479,179.620,15.000],[0.00000000,0.71659170,0.69749289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_594()
    MoveL [[68.688,179.972,6.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.688,179.972,5.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.688,179.972,0.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.595,174.128,-3.653],[0.00000000,0.52325537,0.85217593,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.560,171.973,-5.000],[0.00000000,0.52330437,0.85214584,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.489,167.542,-5.000],[0.00000000,0.52340516,0.85208394,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.391,161.638,-5.000],[0.00000000,0.52364266,0.85193801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.301,156.416,-5.000],[0.00000000,0.52394739,0.85175063,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.219,151.876,-5.000],[0.00000000,0.52435284,0.85150109,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[68.186,150.171,-5.000],[0.00000000,0.52452230,0.85139671,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[68.145,148.017,-3.653],[0.00000000,0.52473648,0.85126472,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,0.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,5.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,6.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.029,142.173,15.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_595()
    MoveL [[62.798,180.066,6.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.798,180.066,5.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.798,180.066,0.000],[0.00000000,0.52321060,0.85220342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.705,174.222,-3.653],[0.00000000,0.52325536,0.85217593,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.670,172.067,-5.000],[0.00000000,0.52330439,0.85214583,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.599,167.638,-5.000],[0.00000000,0.52340516,0.85208394,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.501,161.738,-5.000],[0.00000000,0.52364265,0.85193801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.411,156.520,-5.000],[0.00000000,0.52394738,0.85175063,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.329,151.985,-5.000],[0.00000000,0.52435281,0.85150111,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[62.296,150.288,-5.000],[0.00000000,0.52452185,0.85139699,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[62.255,148.133,-3.653],[0.00000000,0.52473645,0.85126474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,0.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,5.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,6.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.139,142.290,15.000],[0.00000000,0.52488695,0.85117195,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_596()
    MoveL [[80.180,159.490,6.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.180,159.490,5.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.180,159.490,0.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.796,161.763,-3.653],[0.00000000,0.43238605,0.90168859,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.826,162.638,-5.000],[0.00000000,0.43600099,0.89994619,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.498,165.005,-5.000],[0.00000000,0.44574570,0.89515963,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.824,168.304,-5.000],[0.00000000,0.46530467,0.88515059,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.773,171.656,-5.000],[0.00000000,0.48439632,0.87484868,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.982,173.351,-5.000],[0.00000000,0.49939243,0.86637590,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.348,175.057,-5.000],[0.00000000,0.51240314,0.85874503,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.871,176.775,-5.000],[0.00000000,0.52628241,0.85030984,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.550,178.502,-5.000],[0.00000000,0.54108140,0.84097023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.385,180.239,-5.000],[0.00000000,0.55684641,0.83061548,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[42.004,180.570,-5.000],[0.00000000,0.55920411,0.82903001,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[40.377,181.983,-3.653],[0.00000000,0.56921213,0.82219070,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,0.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,5.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,6.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.045,185.907,15.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_597()
    MoveL [[77.889,154.063,6.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.889,154.063,5.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.889,154.063,0.000],[0.00000000,0.42820440,0.90368191,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[72.504,156.337,-3.653],[0.00000000,0.43238999,0.90168670,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.535,157.212,-5.000],[0.00000000,0.43590712,0.89999166,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.001,159.670,-5.000],[0.00000000,0.44575531,0.89515485,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.095,163.083,-5.000],[0.00000000,0.46531860,0.88514327,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.785,166.580,-5.000],[0.00000000,0.48440725,0.87484262,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.853,168.360,-5.000],[0.00000000,0.49939846,0.86637243,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.070,170.163,-5.000],[0.00000000,0.51241040,0.85874069,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.435,171.990,-5.000],[0.00000000,0.52629115,0.85030443,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.949,173.840,-5.000],[0.00000000,0.54109186,0.84096349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.612,175.715,-5.000],[0.00000000,0.55685887,0.83060713,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[38.050,176.204,-5.000],[0.00000000,0.56004440,0.82846260,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[36.423,177.617,-3.653],[0.00000000,0.56921887,0.82218604,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,0.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,5.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,6.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.091,181.541,15.000],[0.00000000,0.57346223,0.81923200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_598()
    MoveL [[31.159,205.396,6.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.159,205.396,5.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.159,205.396,0.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.907,210.790,-3.653],[0.00000000,0.74120915,0.67127415,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.113,212.793,-5.000],[0.00000000,0.74668084,0.66518248,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[27.621,214.034,-5.000],[0.00000000,0.75004424,0.66138766,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[26.424,217.391,-5.000],[0.00000000,0.76122863,0.64848360,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.315,220.861,-5.000],[0.00000000,0.77168751,0.63600188,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.295,224.443,-5.000],[0.00000000,0.78146123,0.62395380,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.363,228.139,-5.000],[0.00000000,0.79059094,0.61234464,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.518,231.948,-5.000],[0.00000000,0.80109495,0.59853729,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.470,237.782,-5.000],[0.00000000,0.80828066,0.58879740,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.089,239.903,-3.653],[0.00000000,0.81086355,0.58523526,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,0.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,5.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,6.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.202,245.680,15.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_599()
    MoveL [[36.595,207.666,6.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.595,207.666,5.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.595,207.666,0.000],[0.00000000,0.73816720,0.67461780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.343,213.060,-3.653],[0.00000000,0.74121129,0.67127180,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.549,215.063,-5.000],[0.00000000,0.74703410,0.66478572,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[33.134,216.108,-5.000],[0.00000000,0.75004827,0.66138309,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[32.005,219.275,-5.000],[0.00000000,0.76123223,0.64847936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.955,222.563,-5.000],[0.00000000,0.77169071,0.63599799,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.985,225.970,-5.000],[0.00000000,0.78146406,0.62395026,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.095,229.497,-5.000],[0.00000000,0.79059341,0.61234145,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.286,233.144,-5.000],[0.00000000,0.80109988,0.59853068,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.292,238.676,-5.000],[0.00000000,0.80818238,0.58893229,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.911,240.797,-3.653],[0.00000000,0.81086726,0.58523011,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,0.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,5.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,6.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.024,246.574,15.000],[0.00000000,0.81456728,0.58006909,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_600()
    MoveL [[24.551,244.424,6.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.551,244.424,5.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.551,244.424,0.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.753,239.010,-3.653],[0.00000000,0.74410918,0.66805802,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.532,237.000,-5.000],[0.00000000,0.74979721,0.66166770,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[27.873,236.117,-5.000],[0.00000000,0.75227881,0.65884489,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[28.922,233.125,-5.000],[0.00000000,0.76261687,0.64685045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.899,230.033,-5.000],[0.00000000,0.77228065,0.63528151,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.806,226.841,-5.000],[0.00000000,0.78131182,0.62414088,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.642,223.549,-5.000],[0.00000000,0.78975152,0.61342688,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.408,220.157,-5.000],[0.00000000,0.79946961,0.60070653,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.336,215.191,-5.000],[0.00000000,0.80583364,0.59214200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.732,213.073,-3.653],[0.00000000,0.80852069,0.58846775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,0.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,5.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,6.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.671,207.304,15.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_601()
    MoveL [[19.095,242.205,6.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.095,242.205,5.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.095,242.205,0.000],[0.00000000,0.74129500,0.67117936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[21.297,236.790,-3.653],[0.00000000,0.74411135,0.66805561,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.075,234.781,-5.000],[0.00000000,0.75018203,0.66123137,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[22.346,234.081,-5.000],[0.00000000,0.75228289,0.65884023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[23.333,231.264,-5.000],[0.00000000,0.76262047,0.64684621,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.257,228.341,-5.000],[0.00000000,0.77228381,0.63527767,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.117,225.312,-5.000],[0.00000000,0.78131458,0.62413742,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.914,222.175,-5.000],[0.00000000,0.78975392,0.61342379,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.646,218.932,-5.000],[0.00000000,0.79947437,0.60070020,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.522,214.245,-5.000],[0.00000000,0.80572730,0.59228669,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.918,212.127,-3.653],[0.00000000,0.80852427,0.58846283,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,0.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,5.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,6.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.857,206.358,15.000],[0.00000000,0.81195635,0.58371816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_602()
    MoveL [[20.197,220.550,6.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.197,220.550,5.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.197,220.550,0.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.531,225.103,-3.653],[0.00000000,0.63849280,0.76962779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[15.592,226.302,-4.605],[0.00000000,0.64607868,0.76327082,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[15.215,226.809,-5.000],[0.00000000,0.65106961,0.75901803,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[14.673,227.541,-5.000],[0.00000000,0.65821130,0.75283324,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[12.894,230.137,-5.000],[0.00000000,0.67416008,0.73858526,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.195,232.891,-5.000],[0.00000000,0.69104500,0.72281174,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.574,235.803,-5.000],[0.00000000,0.70651075,0.70770231,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.030,238.871,-5.000],[0.00000000,0.72066248,0.69328608,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.561,242.096,-5.000],[0.00000000,0.73360706,0.67957390,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[6.415,242.451,-5.000],[0.00000000,0.73486082,0.67821794,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[5.168,245.478,-2.954],[0.00000000,0.74544925,0.66656238,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.849,249.016,-0.594],[0.00000000,0.74793230,0.66377502,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,0.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,5.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,6.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.500,249.900,15.000],[0.00000000,0.74476525,0.66732655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_603()
    MoveL [[24.785,224.245,6.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.785,224.245,5.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.785,224.245,0.000],[0.00000000,0.63591310,0.77176067,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[21.119,228.797,-3.653],[0.00000000,0.63849485,0.76962609,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[20.277,229.873,-4.507],[0.00000000,0.64608266,0.76326745,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[19.807,230.506,-5.000],[0.00000000,0.65298705,0.75736908,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[19.448,230.990,-5.000],[0.00000000,0.65822031,0.75282536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[17.834,233.347,-5.000],[0.00000000,0.67417319,0.73857330,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.278,235.869,-5.000],[0.00000000,0.69105625,0.72280098,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.780,238.559,-5.000],[0.00000000,0.70652027,0.70769280,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.343,241.414,-5.000],[0.00000000,0.72067045,0.69327780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[12.842,242.516,-5.000],[0.00000000,0.72541672,0.68830995,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[11.967,244.437,-3.681],[0.00000000,0.73361367,0.67956676,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.653,247.627,-1.524],[0.00000000,0.74306282,0.66922167,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,0.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,5.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,6.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.768,249.900,15.000],[0.00000000,0.74633939,0.66556556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_604()
    MoveL [[17.249,200.545,6.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.249,200.545,5.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.249,200.545,0.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.940,195.356,-3.653],[0.00000000,0.70712327,0.70709029,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.958,193.457,-5.000],[0.00000000,0.70198867,0.71218811,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[21.380,192.672,-5.000],[0.00000000,0.69985486,0.71428508,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[22.932,189.956,-5.000],[0.00000000,0.68816910,0.72555034,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.375,184.432,-5.000],[0.00000000,0.67269916,0.73991610,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.270,178.786,-5.000],[0.00000000,0.65615492,0.75462621,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.320,174.739,-5.000],[0.00000000,0.64795557,0.76167813,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.617,173.019,-3.653],[0.00000000,0.64444554,0.76465021,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,0.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,5.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,6.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.226,168.421,15.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_605()
    MoveL [[12.019,197.833,6.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.019,197.833,5.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.019,197.833,0.000],[0.00000000,0.70958957,0.70461525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[14.710,192.644,-3.653],[0.00000000,0.70712483,0.70708873,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.729,190.745,-5.000],[0.00000000,0.70225228,0.71192819,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[16.227,189.817,-5.000],[0.00000000,0.69985783,0.71428217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[17.857,186.967,-5.000],[0.00000000,0.68817526,0.72554450,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.451,181.199,-5.000],[0.00000000,0.67270774,0.73990830,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.494,175.337,-5.000],[0.00000000,0.65616170,0.75462032,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.686,171.102,-5.000],[0.00000000,0.64784872,0.76176902,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.983,169.381,-3.653],[0.00000000,0.64444854,0.76464768,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,0.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,5.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,6.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.592,164.784,15.000],[0.00000000,0.64069967,0.76779159,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_606()
    MoveL [[87.182,183.930,6.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.182,183.930,5.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[87.182,183.930,0.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[88.085,178.155,-3.653],[0.00000000,0.44901680,0.89352331,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.413,176.025,-5.000],[0.00000000,0.44947742,0.89329169,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.260,170.524,-5.000],[0.00000000,0.45066673,0.89269228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.329,163.341,-5.000],[0.00000000,0.45308399,0.89146784,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.987,158.741,-5.000],[0.00000000,0.45444641,0.89077408,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.292,156.608,-3.653],[0.00000000,0.45507782,0.89045167,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,0.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,5.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,6.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.101,150.819,15.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_607()
    MoveL [[81.362,183.020,6.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.362,183.020,5.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.362,183.020,0.000],[0.00000000,0.44849946,0.89378310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.265,177.245,-3.653],[0.00000000,0.44901675,0.89352334,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.593,175.115,-5.000],[0.00000000,0.44947902,0.89329089,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.436,169.641,-5.000],[0.00000000,0.45066658,0.89269235,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.501,162.490,-5.000],[0.00000000,0.45308378,0.89146794,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.153,157.926,-5.000],[0.00000000,0.45444286,0.89077589,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.458,155.792,-3.653],[0.00000000,0.45507770,0.89045173,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,0.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,5.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,6.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.267,150.004,15.000],[0.00000000,0.45578706,0.89008885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_608()
    MoveL [[144.667,66.522,6.000],[0.00000000,0.06264495,0.99803588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.667,66.522,5.000],[0.00000000,0.06264495,0.99803588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.667,66.522,0.000],[0.00000000,0.06264495,0.99803588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.137,68.581,-3.653],[0.00000000,0.06620618,0.99780596,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.164,69.312,-5.000],[0.00000000,0.06885428,0.99762673,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.890,71.735,-5.000],[0.00000000,0.07763594,0.99698178,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.176,74.428,-5.000],[0.00000000,0.09453615,0.99552143,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.996,76.660,-5.000],[0.00000000,0.11401256,0.99347931,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.259,77.925,-5.000],[0.00000000,0.12565771,0.99207366,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.354,78.429,-3.653],[0.00000000,0.13028879,0.99147609,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,0.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,5.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,6.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.068,79.661,15.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_609()
    MoveL [[146.743,61.009,6.000],[0.00000000,0.06264495,0.99803588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.743,61.009,5.000],[0.00000000,0.06264495,0.99803588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.743,61.009,0.000],[0.00000000,0.06264495,0.99803588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[152.213,63.069,-3.653],[0.00000000,0.06620389,0.99780612,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.240,63.799,-5.000],[0.00000000,0.06890160,0.99762346,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.803,66.164,-5.000],[0.00000000,0.07763025,0.99698222,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.898,68.795,-5.000],[0.00000000,0.09452764,0.99552224,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.497,70.964,-5.000],[0.00000000,0.11399961,0.99348079,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.501,72.167,-5.000],[0.00000000,0.12547876,0.99209631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.596,72.671,-3.653],[0.00000000,0.13028096,0.99147712,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,0.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,5.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,6.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.310,73.903,15.000],[0.00000000,0.13612456,0.99069173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_610()
    MoveL [[197.406,153.711,6.000],[0.00000000,0.51195472,0.85901243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.406,153.711,5.000],[0.00000000,0.51195472,0.85901243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.406,153.711,0.000],[0.00000000,0.51195472,0.85901243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.345,159.556,-3.653],[0.00000000,0.51210312,0.85892398,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.324,161.710,-5.000],[0.00000000,0.51230338,0.85880455,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.304,163.753,-5.000],[0.00000000,0.51249315,0.85869131,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.263,168.544,-5.000],[0.00000000,0.51292316,0.85843453,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.222,173.928,-5.000],[0.00000000,0.51326253,0.85823166,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.180,179.906,-5.000],[0.00000000,0.51353724,0.85806731,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.138,186.477,-5.000],[0.00000000,0.51376420,0.85793143,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.108,191.487,-5.000],[0.00000000,0.51386817,0.85786917,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.095,193.642,-3.653],[0.00000000,0.51391289,0.85784238,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,0.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,5.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,6.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.062,199.487,15.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_611()
    MoveL [[191.516,153.650,6.000],[0.00000000,0.51195472,0.85901243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.516,153.650,5.000],[0.00000000,0.51195472,0.85901243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.516,153.650,0.000],[0.00000000,0.51195472,0.85901243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.455,159.494,-3.653],[0.00000000,0.51210310,0.85892399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.434,161.649,-5.000],[0.00000000,0.51230299,0.85880478,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.414,163.699,-5.000],[0.00000000,0.51249312,0.85869133,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.373,168.496,-5.000],[0.00000000,0.51292315,0.85843453,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.331,173.885,-5.000],[0.00000000,0.51326252,0.85823166,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.289,179.867,-5.000],[0.00000000,0.51353724,0.85806731,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.247,186.441,-5.000],[0.00000000,0.51376420,0.85793144,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.218,191.453,-5.000],[0.00000000,0.51386818,0.85786916,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.205,193.608,-3.653],[0.00000000,0.51391289,0.85784238,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,0.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,5.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,6.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.171,199.453,15.000],[0.00000000,0.51395835,0.85781514,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_612()
    MoveL [[199.903,190.753,6.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.903,190.753,5.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.903,190.753,0.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.058,190.670,-3.653],[0.00000000,0.23297714,0.97248221,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.904,190.635,-5.000],[0.00000000,0.23259725,0.97257314,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.762,190.519,-5.000],[0.00000000,0.23133782,0.97287348,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.953,190.335,-5.000],[0.00000000,0.22896159,0.97343546,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.631,190.118,-5.000],[0.00000000,0.22629532,0.97405874,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.951,189.937,-5.000],[0.00000000,0.22471001,0.97442568,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.797,189.869,-3.653],[0.00000000,0.22410878,0.97456414,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,0.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,5.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,6.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.955,189.664,15.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_613()
    MoveL [[199.986,184.863,6.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.986,184.863,5.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.986,184.863,0.000],[0.00000000,0.23349471,0.97235807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.142,184.780,-3.653],[0.00000000,0.23297718,0.97248220,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.987,184.745,-5.000],[0.00000000,0.23259625,0.97257338,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.871,184.629,-5.000],[0.00000000,0.23133791,0.97287346,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.091,184.446,-5.000],[0.00000000,0.22896172,0.97343543,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.801,184.230,-5.000],[0.00000000,0.22629550,0.97405870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.157,184.050,-5.000],[0.00000000,0.22471294,0.97442501,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.003,183.981,-3.653],[0.00000000,0.22410889,0.97456411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,0.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,5.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,6.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.162,183.777,15.000],[0.00000000,0.22333424,0.97474192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_614()
    MoveL [[135.103,233.598,6.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.103,233.598,5.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.103,233.598,0.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.582,235.518,-3.653],[0.00000000,0.39921166,0.91685880,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.549,236.231,-5.000],[0.00000000,0.39969108,0.91664990,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.709,237.926,-5.000],[0.00000000,0.40083143,0.91615182,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.477,240.143,-5.000],[0.00000000,0.40334418,0.91504834,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.886,242.170,-5.000],[0.00000000,0.40646174,0.91366780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.935,244.008,-5.000],[0.00000000,0.41043305,0.91189073,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.620,245.658,-5.000],[0.00000000,0.41566606,0.90951730,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[99.941,246.326,-5.000],[0.00000000,0.41790431,0.90849105,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[97.939,247.122,-3.653],[0.00000000,0.42057019,0.90726001,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,0.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,5.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,6.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[92.526,249.328,15.000],[0.00000000,0.42247956,0.90637245,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_615()
    MoveL [[137.038,239.161,6.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.038,239.161,5.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.038,239.161,0.000],[0.00000000,0.39872133,0.91707214,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.518,241.082,-3.653],[0.00000000,0.39921157,0.91685883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.484,241.794,-5.000],[0.00000000,0.39969269,0.91664920,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.669,243.481,-5.000],[0.00000000,0.40083119,0.91615193,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.468,245.687,-5.000],[0.00000000,0.40334374,0.91504854,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.288,247.203,-5.000],[0.00000000,0.40569020,0.91401064,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[112.914,247.701,-4.087],[0.00000000,0.40646085,0.91366820,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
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
    MoveL [[111.069,248.130,-1.107],[0.00000000,0.84910431,0.52822521,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.179,244.008,-3.684],[0.00000000,0.84951115,0.52757066,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.233,241.903,-5.000],[0.00000000,0.84961349,0.52740583,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.299,239.339,-5.000],[0.00000000,0.84973806,0.52720510,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.429,234.122,-5.000],[0.00000000,0.84991917,0.52691310,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.569,228.357,-5.000],[0.00000000,0.85006708,0.52667443,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.668,224.199,-5.000],[0.00000000,0.85013044,0.52657216,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.720,222.044,-3.653],[0.00000000,0.85016325,0.52651917,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,0.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,5.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,6.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.857,216.201,15.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_617()
    MoveL [[105.125,249.900,6.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.125,249.900,5.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.125,249.900,0.000],[0.00000000,0.84885784,0.52862119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.181,247.970,-1.207],[0.00000000,0.84912119,0.52819808,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.290,243.854,-3.780],[0.00000000,0.84951117,0.52757064,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.341,241.903,-5.000],[0.00000000,0.84960612,0.52741771,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.410,239.190,-5.000],[0.00000000,0.84973807,0.52720509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.540,233.977,-5.000],[0.00000000,0.84991917,0.52691309,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.680,228.216,-5.000],[0.00000000,0.85006708,0.52667443,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.779,224.060,-5.000],[0.00000000,0.85013042,0.52657218,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.830,221.906,-3.653],[0.00000000,0.85016326,0.52651917,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,0.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,5.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,6.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.968,216.062,15.000],[0.00000000,0.85019252,0.52647191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_618()
    MoveL [[115.793,242.670,6.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.793,242.670,5.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.793,242.670,0.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[110.231,240.872,-3.653],[0.00000000,0.91975303,0.39249759,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.192,240.175,-5.000],[0.00000000,0.91647207,0.40009868,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[106.996,239.765,-5.000],[0.00000000,0.91451734,0.40454670,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[103.863,238.567,-5.000],[0.00000000,0.90709283,0.42093064,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.833,237.280,-5.000],[0.00000000,0.89910626,0.43773043,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.904,235.903,-5.000],[0.00000000,0.89053954,0.45490585,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.077,234.436,-5.000],[0.00000000,0.88137972,0.47240851,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.351,232.881,-5.000],[0.00000000,0.87162015,0.49018191,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.726,231.236,-5.000],[0.00000000,0.86126152,0.50816198,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.200,229.502,-5.000],[0.00000000,0.85031268,0.52627782,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.773,227.678,-5.000],[0.00000000,0.83879138,0.54445296,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[84.109,227.133,-5.000],[0.00000000,0.83625265,0.54834433,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_43, tBrush \WObj:=wCanvas;
    MoveL [[82.444,225.765,-3.653],[0.00000000,0.82980189,0.55805808,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,0.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,5.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,6.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.009,221.958,15.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_619()
    MoveL [[113.981,248.275,6.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.981,248.275,5.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[113.981,248.275,0.000],[0.00000000,0.92143202,0.38853962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[108.419,246.478,-3.653],[0.00000000,0.91975213,0.39249970,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.380,245.780,-5.000],[0.00000000,0.91665741,0.39967386,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[104.990,245.304,-5.000],[0.00000000,0.91451544,0.40455099,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[101.660,244.031,-5.000],[0.00000000,0.90709080,0.42093502,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.428,242.657,-5.000],[0.00000000,0.89910413,0.43773482,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.295,241.184,-5.000],[0.00000000,0.89053733,0.45491017,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.261,239.610,-5.000],[0.00000000,0.88137749,0.47241265,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.328,237.936,-5.000],[0.00000000,0.87161798,0.49018577,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.495,236.161,-5.000],[0.00000000,0.86125947,0.50816544,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.763,234.286,-5.000],[0.00000000,0.85031085,0.52628078,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.133,232.310,-5.000],[0.00000000,0.83878984,0.54445533,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[80.271,231.602,-5.000],[0.00000000,0.83574877,0.54911201,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[78.606,230.235,-3.653],[0.00000000,0.82980120,0.55805911,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,0.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,5.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,6.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.172,226.427,15.000],[0.00000000,0.82673813,0.56258693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_620()
    MoveL [[79.568,234.692,6.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.568,234.692,5.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.568,234.692,0.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.189,228.859,-3.653],[0.00000000,0.87209819,0.48933092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.059,226.708,-5.000],[0.00000000,0.87133482,0.49068893,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[78.957,225.018,-5.000],[0.00000000,0.87073370,0.49175484,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[78.714,220.517,-5.000],[0.00000000,0.86927139,0.49433517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.463,215.356,-5.000],[0.00000000,0.86815562,0.49629207,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.203,209.538,-5.000],[0.00000000,0.86727604,0.49782756,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.934,203.063,-5.000],[0.00000000,0.86656470,0.49906475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.656,195.931,-5.000],[0.00000000,0.86597747,0.50008301,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.448,190.298,-5.000],[0.00000000,0.86569929,0.50056441,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.368,188.144,-3.653],[0.00000000,0.86559289,0.50074839,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,0.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,5.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,6.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.159,182.303,15.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_621()
    MoveL [[73.690,235.074,6.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.690,235.074,5.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.690,235.074,0.000],[0.00000000,0.87262827,0.48838500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.311,229.241,-3.653],[0.00000000,0.87209869,0.48933002,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.181,227.090,-5.000],[0.00000000,0.87134468,0.49067143,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[73.075,225.353,-5.000],[0.00000000,0.87073440,0.49175360,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[72.831,220.817,-5.000],[0.00000000,0.86927167,0.49433466,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.579,215.630,-5.000],[0.00000000,0.86815575,0.49629184,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.318,209.791,-5.000],[0.00000000,0.86727610,0.49782744,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.048,203.300,-5.000],[0.00000000,0.86656473,0.49906469,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.769,196.155,-5.000],[0.00000000,0.86597750,0.50008297,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.561,190.509,-5.000],[0.00000000,0.86569915,0.50056467,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.482,188.356,-3.653],[0.00000000,0.86559290,0.50074838,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,0.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,5.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,6.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.272,182.514,15.000],[0.00000000,0.86547536,0.50095150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_622()
    MoveL [[37.264,183.720,6.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.264,183.720,5.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.264,183.720,0.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.075,178.163,-3.653],[0.00000000,0.76386083,0.64538099,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.754,176.117,-5.000],[0.00000000,0.76302610,0.64636767,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.383,171.207,-5.000],[0.00000000,0.76101698,0.64873196,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.572,164.871,-5.000],[0.00000000,0.75663881,0.65383310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.641,159.156,-5.000],[0.00000000,0.75127922,0.65998449,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.588,154.064,-5.000],[0.00000000,0.74457145,0.66754278,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.597,151.595,-5.000],[0.00000000,0.74124306,0.67123672,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.411,149.600,-3.653],[0.00000000,0.73854047,0.67420915,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,0.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,5.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,6.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.694,144.219,15.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_623()
    MoveL [[31.663,181.895,6.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.663,181.895,5.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.663,181.895,0.000],[0.00000000,0.76472609,0.64435549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.475,176.337,-3.653],[0.00000000,0.76386049,0.64538140,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.153,174.292,-5.000],[0.00000000,0.76303305,0.64635947,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.804,169.319,-5.000],[0.00000000,0.76101605,0.64873305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.018,162.909,-5.000],[0.00000000,0.75663719,0.65383497,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.119,157.104,-5.000],[0.00000000,0.75127620,0.65998793,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.109,151.902,-5.000],[0.00000000,0.74456541,0.66754951,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.174,149.295,-5.000],[0.00000000,0.74115703,0.67133171,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.989,147.300,-3.653],[0.00000000,0.73853639,0.67421362,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,0.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,5.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,6.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.271,141.919,15.000],[0.00000000,0.73626166,0.67669695,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_624()
    MoveL [[45.263,138.213,6.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.263,138.213,5.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.263,138.213,0.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.623,143.824,-3.653],[0.00000000,0.77445276,0.63263175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.017,145.892,-5.000],[0.00000000,0.77440426,0.63269111,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.585,154.200,-5.000],[0.00000000,0.77420938,0.63292957,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.644,164.206,-5.000],[0.00000000,0.77386632,0.63334897,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.411,171.773,-5.000],[0.00000000,0.77365261,0.63361000,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.801,173.840,-3.653],[0.00000000,0.77359423,0.63368128,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,0.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,5.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,6.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.143,179.445,15.000],[0.00000000,0.77350004,0.63379625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_625()
    MoveL [[50.917,139.866,6.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.917,139.866,5.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.917,139.866,0.000],[0.00000000,0.77453098,0.63253597,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.277,145.476,-3.653],[0.00000000,0.77445276,0.63263175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.672,147.544,-5.000],[0.00000000,0.77440428,0.63269108,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.237,155.858,-5.000],[0.00000000,0.77420937,0.63292957,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.295,165.870,-5.000],[0.00000000,0.77386632,0.63334897,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.059,173.444,-5.000],[0.00000000,0.77365257,0.63361005,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.449,175.510,-3.653],[0.00000000,0.77359423,0.63368129,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[132.803,169.729,-4.412],[0.00000000,0.63174325,0.77517770,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[133.186,168.869,-5.000],[0.00000000,0.63158784,0.77530433,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[133.614,167.907,-5.000],[0.00000000,0.63141848,0.77544226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[135.285,164.438,-5.000],[0.00000000,0.63045643,0.77622464,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.004,161.144,-5.000],[0.00000000,0.62881573,0.77755436,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.769,158.026,-5.000],[0.00000000,0.62645747,0.77945561,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.577,155.085,-5.000],[0.00000000,0.62334306,0.78194848,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.426,152.322,-5.000],[0.00000000,0.61943597,0.78504718,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.313,149.737,-5.000],[0.00000000,0.61470400,0.78875788,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.236,147.329,-5.000],[0.00000000,0.60912244,0.79307619,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.190,145.099,-5.000],[0.00000000,0.60267795,0.79798452,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.173,143.046,-5.000],[0.00000000,0.59537333,0.80344919,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[151.213,142.074,-5.000],[0.00000000,0.59175803,0.80611565,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[152.181,141.168,-5.000],[0.00000000,0.58723308,0.80941788,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[153.197,140.315,-5.000],[0.00000000,0.58298240,0.81248478,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[154.212,139.463,-5.000],[0.00000000,0.58117395,0.81377935,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[155.235,138.674,-5.000],[0.00000000,0.57363828,0.81910874,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[156.262,137.927,-5.000],[0.00000000,0.56874168,0.82251620,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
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
    MoveL [[128.100,170.125,-4.091],[0.00000000,0.64966873,0.76021743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[128.619,168.766,-5.000],[0.00000000,0.65068408,0.75934855,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[129.561,166.296,-5.000],[0.00000000,0.65254796,0.75774742,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.083,162.623,-5.000],[0.00000000,0.65236133,0.75790810,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.665,159.108,-5.000],[0.00000000,0.65155617,0.75860040,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.306,155.751,-5.000],[0.00000000,0.65009784,0.75985051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.008,152.550,-5.000],[0.00000000,0.64795165,0.76168147,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.769,149.507,-5.000],[0.00000000,0.64508422,0.76411148,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.591,146.622,-5.000],[0.00000000,0.64146529,0.76715206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.473,143.893,-5.000],[0.00000000,0.63707015,0.77080583,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.415,141.322,-5.000],[0.00000000,0.63188264,0.77506408,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.417,138.908,-5.000],[0.00000000,0.62589887,0.77990423,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.479,136.651,-5.000],[0.00000000,0.61913151,0.78528732,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.601,134.552,-5.000],[0.00000000,0.61426195,0.78910218,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[150.684,133.561,-5.000],[0.00000000,0.60767465,0.79418607,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[151.783,132.610,-5.000],[0.00000000,0.60348704,0.79737281,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[152.896,131.698,-5.000],[0.00000000,0.59914878,0.80063771,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[154.025,130.825,-5.000],[0.00000000,0.59754403,0.80183610,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[156.678,128.832,-5.000],[0.00000000,0.59671038,0.80245668,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,0.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,6.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[163.076,124.029,15.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_628()
    MoveL [[122.466,173.456,6.000],[0.00000000,0.65222648,0.75802416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.466,173.456,5.000],[0.00000000,0.65222648,0.75802416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.466,173.456,0.000],[0.00000000,0.65222648,0.75802416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.208,168.699,-3.166],[0.00000000,0.65934012,0.75184480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.112,165.907,-5.000],[0.00000000,0.66813674,0.74403851,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[125.509,164.684,-5.000],[0.00000000,0.67197249,0.74057611,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[126.881,160.809,-5.000],[0.00000000,0.67229979,0.74027900,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.325,157.073,-5.000],[0.00000000,0.67202601,0.74052754,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.844,153.476,-5.000],[0.00000000,0.67111444,0.74135376,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.439,150.016,-5.000],[0.00000000,0.66952759,0.74278718,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.113,146.693,-5.000],[0.00000000,0.66722844,0.74485315,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.869,143.507,-5.000],[0.00000000,0.66418220,0.74757073,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.711,140.457,-5.000],[0.00000000,0.66035877,0.75095026,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.640,137.544,-5.000],[0.00000000,0.65573575,0.75499048,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.661,134.770,-5.000],[0.00000000,0.65030230,0.75967553,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.776,132.134,-5.000],[0.00000000,0.64406363,0.76497192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.990,129.641,-5.000],[0.00000000,0.63960051,0.76870748,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[146.134,128.449,-5.000],[0.00000000,0.63336118,0.77385633,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[147.304,127.293,-5.000],[0.00000000,0.62940007,0.77708143,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[148.499,126.174,-5.000],[0.00000000,0.62527705,0.78040285,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[149.110,125.633,-5.000],[0.00000000,0.62318451,0.78207484,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[149.721,125.093,-5.000],[0.00000000,0.61073661,0.79183381,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[150.328,124.637,-5.000],[0.00000000,0.59581835,0.80311923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[150.373,124.603,-4.965],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[156.725,119.833,0.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.725,119.833,5.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.725,119.833,6.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.725,119.833,15.000],[0.00000000,0.59469790,0.80394926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_629()
    MoveL [[173.331,73.404,6.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.331,73.404,5.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.331,73.404,0.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.030,74.703,-3.653],[0.00000000,0.13509295,0.99083293,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.140,75.141,-5.000],[0.00000000,0.14344556,0.98965821,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[182.129,75.347,-5.000],[0.00000000,0.14735911,0.98908306,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[185.846,76.003,-5.000],[0.00000000,0.16027484,0.98707243,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.170,76.667,-5.000],[0.00000000,0.16995507,0.98545181,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.096,77.338,-5.000],[0.00000000,0.17747574,0.98412518,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.619,78.015,-5.000],[0.00000000,0.18348508,0.98302250,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.596,78.458,-5.000],[0.00000000,0.18598778,0.98255206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.737,78.696,-3.653],[0.00000000,0.18733508,0.98229607,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.549,79.316,0.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.549,79.316,5.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.549,79.316,6.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.549,79.316,15.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_630()
    MoveL [[172.021,79.147,6.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.021,79.147,5.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.021,79.147,0.000],[0.00000000,0.13026487,0.99147923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[177.720,80.447,-3.653],[0.00000000,0.13506782,0.99083636,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.830,80.885,-5.000],[0.00000000,0.14289425,0.98973796,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[181.025,81.133,-5.000],[0.00000000,0.14732458,0.98908820,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[184.891,81.816,-5.000],[0.00000000,0.16026136,0.98707462,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.328,82.497,-5.000],[0.00000000,0.16994909,0.98545284,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.342,83.180,-5.000],[0.00000000,0.17747282,0.98412570,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.936,83.866,-5.000],[0.00000000,0.18348354,0.98302278,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.971,84.315,-5.000],[0.00000000,0.18599957,0.98254983,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.113,84.554,-3.653],[0.00000000,0.18733454,0.98229617,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.925,85.173,0.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.925,85.173,5.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[211.925,85.173,6.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[211.925,85.173,15.000],[0.00000000,0.18849621,0.98207392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_631()
    MoveL [[204.189,81.645,6.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.189,81.645,5.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.189,81.645,0.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.120,77.319,-3.653],[0.00000000,0.16658952,0.98602633,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.610,75.762,-5.000],[0.00000000,0.15321145,0.98819343,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[210.212,75.134,-5.000],[0.00000000,0.14779969,0.98901732,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[212.455,73.015,-5.000],[0.00000000,0.12351924,0.99234218,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.846,70.962,-5.000],[0.00000000,0.10033683,0.99495353,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.387,68.975,-5.000],[0.00000000,0.07828575,0.99693096,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.074,67.054,-5.000],[0.00000000,0.05737562,0.99835266,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.909,65.197,-5.000],[0.00000000,0.03759668,0.99929299,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.891,63.403,-5.000],[0.00000000,0.01892400,0.99982093,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[227.134,62.716,-5.000],[0.00000000,0.01360242,0.99990748,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[229.019,61.673,-3.653],[0.00000000,0.00552471,0.99998474,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.183,58.933,0.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[234.183,58.933,5.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.183,58.933,6.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[234.183,58.933,15.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_632()
    MoveL [[208.549,85.607,6.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.549,85.607,5.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.549,85.607,0.000],[0.00000000,0.17297654,0.98492594,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.480,81.281,-3.653],[0.00000000,0.16658223,0.98602757,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.970,79.724,-5.000],[0.00000000,0.15171183,0.98842477,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[214.363,79.314,-5.000],[0.00000000,0.14778527,0.98901947,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[216.395,77.393,-5.000],[0.00000000,0.12350536,0.99234390,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.579,75.520,-5.000],[0.00000000,0.10032382,0.99495484,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.913,73.694,-5.000],[0.00000000,0.07827380,0.99693190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.401,71.916,-5.000],[0.00000000,0.05736484,0.99835328,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.041,70.186,-5.000],[0.00000000,0.03758710,0.99929336,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.834,68.506,-5.000],[0.00000000,0.01891557,0.99982108,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[229.895,67.920,-5.000],[0.00000000,0.01409286,0.99990069,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[231.781,66.877,-3.653],[0.00000000,0.00552078,0.99998476,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.944,64.137,0.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.944,64.137,5.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.944,64.137,6.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.944,64.137,15.000],[0.00000000,0.00118939,0.99999929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_633()
    MoveL [[219.923,68.709,6.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.923,68.709,5.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.923,68.709,0.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.099,68.215,-3.653],[0.00000000,0.19987743,0.97982091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.951,68.040,-5.000],[0.00000000,0.20107625,0.97957559,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[210.741,67.941,-5.000],[0.00000000,0.20175165,0.97943671,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[206.805,67.638,-5.000],[0.00000000,0.20373920,0.97902520,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.291,67.306,-5.000],[0.00000000,0.20523876,0.97871193,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.198,66.945,-5.000],[0.00000000,0.20641086,0.97846541,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.524,66.555,-5.000],[0.00000000,0.20735240,0.97826631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.420,66.280,-5.000],[0.00000000,0.20774978,0.97818200,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.270,66.136,-3.653],[0.00000000,0.20795795,0.97813777,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.437,65.750,0.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.437,65.750,5.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[179.437,65.750,6.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[179.437,65.750,15.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_634()
    MoveL [[219.426,74.578,6.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.426,74.578,5.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.426,74.578,0.000],[0.00000000,0.19914428,0.97997018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[213.601,74.085,-3.653],[0.00000000,0.19987799,0.97982079,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.454,73.909,-5.000],[0.00000000,0.20108861,0.97957305,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[210.276,73.813,-5.000],[0.00000000,0.20175243,0.97943655,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[206.364,73.512,-5.000],[0.00000000,0.20373951,0.97902513,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.868,73.181,-5.000],[0.00000000,0.20523890,0.97871190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.788,72.821,-5.000],[0.00000000,0.20641092,0.97846540,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.126,72.432,-5.000],[0.00000000,0.20735244,0.97826631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.030,72.158,-5.000],[0.00000000,0.20774950,0.97818206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.880,72.014,-3.653],[0.00000000,0.20795796,0.97813776,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.048,71.628,0.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.048,71.628,5.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[179.048,71.628,6.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[179.048,71.628,15.000],[0.00000000,0.20814103,0.97809883,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_635()
    MoveL [[224.420,162.773,6.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[224.420,162.773,5.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[224.420,162.773,0.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.595,163.260,-3.653],[0.00000000,0.28228925,0.95932934,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.449,163.454,-5.000],[0.00000000,0.28380166,0.95888301,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.948,163.953,-5.000],[0.00000000,0.28767515,0.95772805,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.913,164.701,-5.000],[0.00000000,0.29579838,0.95525039,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.494,165.503,-5.000],[0.00000000,0.30545360,0.95220696,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.824,166.044,-5.000],[0.00000000,0.31070081,0.95050776,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.692,166.358,-3.653],[0.00000000,0.31374455,0.94950743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.921,167.285,0.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.921,167.285,5.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.921,167.285,6.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.921,167.285,15.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_636()
    MoveL [[223.929,156.903,6.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.929,156.903,5.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.929,156.903,0.000],[0.00000000,0.28063131,0.95981564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.105,157.390,-3.653],[0.00000000,0.28228999,0.95932912,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.958,157.584,-5.000],[0.00000000,0.28378622,0.95888758,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.373,158.090,-5.000],[0.00000000,0.28767706,0.95772747,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.239,158.849,-5.000],[0.00000000,0.29580155,0.95524941,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.702,159.665,-5.000],[0.00000000,0.30545906,0.95220521,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.890,160.228,-5.000],[0.00000000,0.31077771,0.95048262,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.758,160.542,-3.653],[0.00000000,0.31374802,0.94950628,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.987,161.468,0.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[184.987,161.468,5.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.987,161.468,6.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.987,161.468,15.000],[0.00000000,0.31677892,0.94849940,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_637()
    MoveL [[201.160,198.859,6.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.160,198.859,5.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.160,198.859,0.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.994,193.017,-3.653],[0.00000000,0.52784620,0.84933998,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.940,190.862,-5.000],[0.00000000,0.52693321,0.84990670,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[200.898,189.239,-5.000],[0.00000000,0.52624486,0.85033308,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[200.806,184.769,-5.000],[0.00000000,0.52455988,0.85137356,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.716,179.607,-5.000],[0.00000000,0.52329961,0.85214877,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.629,173.756,-5.000],[0.00000000,0.52232106,0.85274892,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.573,169.370,-5.000],[0.00000000,0.52190819,0.85300166,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.545,167.215,-3.653],[0.00000000,0.52170533,0.85312575,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.475,161.370,0.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.475,161.370,5.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.475,161.370,6.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.475,161.370,15.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_638()
    MoveL [[195.271,199.026,6.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.271,199.026,5.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.271,199.026,0.000],[0.00000000,0.52847642,0.84894798,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.106,193.183,-3.653],[0.00000000,0.52784664,0.84933970,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.051,191.029,-5.000],[0.00000000,0.52694142,0.84990160,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[195.009,189.374,-5.000],[0.00000000,0.52624546,0.85033271,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[194.916,184.881,-5.000],[0.00000000,0.52456011,0.85137341,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.826,179.702,-5.000],[0.00000000,0.52329971,0.85214870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.739,173.837,-5.000],[0.00000000,0.52232111,0.85274888,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.682,169.440,-5.000],[0.00000000,0.52190789,0.85300185,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.655,167.285,-3.653],[0.00000000,0.52170535,0.85312574,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.585,161.441,0.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.585,161.441,5.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.585,161.441,6.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.585,161.441,15.000],[0.00000000,0.52152161,0.85323807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_639()
    MoveL [[196.413,142.582,6.000],[0.00000000,0.37302190,0.92782254,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.413,142.582,5.000],[0.00000000,0.37302190,0.92782254,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.413,142.582,0.000],[0.00000000,0.37302190,0.92782254,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.570,148.129,-3.653],[0.00000000,0.37696919,0.92622580,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.926,150.185,-5.000],[0.00000000,0.38710966,0.92203368,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[193.863,150.386,-5.000],[0.00000000,0.38809602,0.92161894,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[193.183,152.816,-5.000],[0.00000000,0.40455724,0.91451268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.912,158.194,-5.000],[0.00000000,0.42400269,0.90566093,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.764,164.256,-5.000],[0.00000000,0.44241373,0.89681107,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.067,168.864,-5.000],[0.00000000,0.45049575,0.89277857,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.744,170.994,-3.653],[0.00000000,0.45422038,0.89088936,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.961,176.787,0.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.961,176.787,5.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.961,176.787,6.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.961,176.787,15.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_640()
    MoveL [[190.823,140.724,6.000],[0.00000000,0.37302190,0.92782254,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.823,140.724,5.000],[0.00000000,0.37302190,0.92782254,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.823,140.724,0.000],[0.00000000,0.37302190,0.92782254,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.980,146.271,-3.653],[0.00000000,0.37696017,0.92622947,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.335,148.328,-5.000],[0.00000000,0.38632590,0.92236235,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[188.214,148.714,-5.000],[0.00000000,0.38808062,0.92162543,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[187.488,151.311,-5.000],[0.00000000,0.40453500,0.91452252,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.149,156.975,-5.000],[0.00000000,0.42397837,0.90567232,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.957,163.272,-5.000],[0.00000000,0.44240029,0.89681770,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.229,168.075,-5.000],[0.00000000,0.45059336,0.89272931,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.906,170.206,-3.653],[0.00000000,0.45421551,0.89089184,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.123,175.998,0.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.123,175.998,5.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.123,175.998,6.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.123,175.998,15.000],[0.00000000,0.45778157,0.88906470,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_641()
    MoveL [[191.876,189.783,6.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.876,189.783,5.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.876,189.783,0.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.820,195.628,-3.653],[0.00000000,0.51225055,0.85883606,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.799,197.783,-5.000],[0.00000000,0.51215559,0.85889269,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.756,202.156,-5.000],[0.00000000,0.51196286,0.85900758,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.692,208.041,-5.000],[0.00000000,0.51151082,0.85927683,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.629,213.283,-5.000],[0.00000000,0.51093892,0.85961702,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.567,217.883,-5.000],[0.00000000,0.51019188,0.86006061,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.505,221.841,-5.000],[0.00000000,0.50917398,0.86066361,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[191.484,223.004,-5.000],[0.00000000,0.50882911,0.86086755,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[191.445,225.159,-3.653],[0.00000000,0.50819013,0.86124491,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.328,231.003,0.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.328,231.003,5.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.328,231.003,6.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.328,231.003,15.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_642()
    MoveL [[185.985,189.727,6.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.985,189.727,5.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.985,189.727,0.000],[0.00000000,0.51233698,0.85878450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.930,195.572,-3.653],[0.00000000,0.51225055,0.85883605,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.908,197.727,-5.000],[0.00000000,0.51215552,0.85889273,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.865,202.095,-5.000],[0.00000000,0.51196287,0.85900758,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.801,207.973,-5.000],[0.00000000,0.51151084,0.85927682,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.739,213.208,-5.000],[0.00000000,0.51093896,0.85961700,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.677,217.798,-5.000],[0.00000000,0.51019198,0.86006055,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.615,221.743,-5.000],[0.00000000,0.50917426,0.86066345,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[185.595,222.886,-5.000],[0.00000000,0.50883314,0.86086517,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[185.555,225.041,-3.653],[0.00000000,0.50819033,0.86124479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.438,230.885,0.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.438,230.885,5.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.438,230.885,6.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.438,230.885,15.000],[0.00000000,0.50779831,0.86147599,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_643()
    MoveL [[135.240,233.261,6.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.240,233.261,5.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.240,233.261,0.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.735,235.226,-3.653],[0.00000000,0.40791103,0.91302168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.724,235.999,-5.000],[0.00000000,0.41144239,0.91143577,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.423,238.805,-5.000],[0.00000000,0.42420695,0.90556528,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.204,242.861,-5.000],[0.00000000,0.44539313,0.89533511,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.266,246.307,-5.000],[0.00000000,0.45446679,0.89076368,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.080,247.393,-3.474],[0.00000000,0.45731624,0.88930414,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.118,249.900,0.000],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.118,249.900,5.000],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.118,249.900,6.000],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.118,249.900,15.000],[0.00000000,0.45885143,0.88851301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_644()
    MoveL [[137.220,238.809,6.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.220,238.809,5.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.220,238.809,0.000],[0.00000000,0.40239962,0.91546411,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.715,240.774,-3.653],[0.00000000,0.40791173,0.91302137,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.703,241.547,-5.000],[0.00000000,0.41154621,0.91138889,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.667,244.251,-5.000],[0.00000000,0.42420845,0.90556457,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.352,246.590,-5.000],[0.00000000,0.43382076,0.90099920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.702,248.195,-2.508],[0.00000000,0.44039207,0.89780556,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.069,249.900,0.000],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[110.069,249.900,5.000],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.069,249.900,6.000],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.069,249.900,15.000],[0.00000000,0.44582010,0.89512258,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_645()
    MoveL [[0.100,177.398,6.000],[0.00000000,0.08202818,0.99663001,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,177.398,5.000],[0.00000000,0.08202818,0.99663001,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,177.398,0.000],[0.00000000,0.08202818,0.99663001,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.869,176.053,-1.389],[0.00000000,0.08096363,0.99671706,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.014,172.932,-4.632],[0.00000000,0.08394817,0.99647012,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[6.479,172.570,-5.000],[0.00000000,0.08465232,0.99641055,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[10.742,169.250,-5.000],[0.00000000,0.09110481,0.99584131,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.366,166.354,-5.000],[0.00000000,0.09411332,0.99556149,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.049,165.009,-3.653],[0.00000000,0.09551063,0.99542841,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.597,161.336,0.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.597,161.336,5.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.597,161.336,6.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.597,161.336,15.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_646()
    MoveL [[0.100,184.616,6.000],[0.00000000,0.07628719,0.99708589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,184.616,5.000],[0.00000000,0.07628719,0.99708589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,184.616,0.000],[0.00000000,0.07628719,0.99708589,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.685,183.440,-1.234],[0.00000000,0.07259740,0.99736133,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.365,180.795,-4.066],[0.00000000,0.07440020,0.99722846,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[6.558,179.896,-5.000],[0.00000000,0.07709103,0.99702406,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[9.598,177.607,-5.000],[0.00000000,0.08394284,0.99647057,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.392,173.873,-5.000],[0.00000000,0.09110244,0.99584153,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.067,170.937,-5.000],[0.00000000,0.09412535,0.99556035,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.751,169.591,-3.653],[0.00000000,0.09550987,0.99542848,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.298,165.919,0.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.298,165.919,5.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.298,165.919,6.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.298,165.919,15.000],[0.00000000,0.09680833,0.99530304,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_647()
    MoveL [[95.718,112.458,6.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.718,112.458,5.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.718,112.458,0.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[101.192,114.508,-3.653],[0.00000000,0.06390904,0.99795573,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.211,115.261,-5.000],[0.00000000,0.06425968,0.99793321,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.459,117.217,-5.000],[0.00000000,0.06517096,0.99787411,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.185,119.697,-5.000],[0.00000000,0.06707389,0.99774801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.369,121.949,-5.000],[0.00000000,0.06933596,0.99759337,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.013,123.972,-5.000],[0.00000000,0.07206960,0.99739961,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.117,125.767,-5.000],[0.00000000,0.07543972,0.99715036,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.682,127.335,-5.000],[0.00000000,0.07969853,0.99681901,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.667,127.995,-5.000],[0.00000000,0.08159602,0.99666549,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.712,128.675,-3.653],[0.00000000,0.08355060,0.99650354,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.269,130.487,0.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.269,130.487,5.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.269,130.487,6.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.269,130.487,15.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_648()
    MoveL [[97.784,106.942,6.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.784,106.942,5.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.784,106.942,0.000],[0.00000000,0.06352037,0.99798054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.258,108.992,-3.653],[0.00000000,0.06390901,0.99795573,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.277,109.744,-5.000],[0.00000000,0.06426049,0.99793316,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.507,111.694,-5.000],[0.00000000,0.06517086,0.99787412,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.212,114.166,-5.000],[0.00000000,0.06707373,0.99774802,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.371,116.409,-5.000],[0.00000000,0.06933568,0.99759339,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.985,118.421,-5.000],[0.00000000,0.07206908,0.99739964,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.051,120.204,-5.000],[0.00000000,0.07543872,0.99715044,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.570,121.755,-5.000],[0.00000000,0.07969640,0.99681918,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.493,122.395,-5.000],[0.00000000,0.08156398,0.99666811,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.538,123.075,-3.653],[0.00000000,0.08354913,0.99650366,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.095,124.887,0.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.095,124.887,5.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.095,124.887,6.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.095,124.887,15.000],[0.00000000,0.08501281,0.99637986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_649()
    MoveL [[103.595,45.782,6.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.595,45.782,5.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.595,45.782,0.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[106.922,40.976,-3.653],[0.00000000,0.23975855,0.97083255,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.133,39.194,-5.000],[0.00000000,0.24112841,0.97049322,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.174,33.244,-5.000],[0.00000000,0.24569699,0.96934668,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.656,24.894,-5.000],[0.00000000,0.25285980,0.96750293,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.369,15.926,-5.000],[0.00000000,0.25915653,0.96583533,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.177,8.169,-5.000],[0.00000000,0.26263664,0.96489481,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.312,6.338,-3.653],[0.00000000,0.26345795,0.96467088,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.364,1.353,0.000],[0.00000000,0.26480762,0.96430126,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.364,1.353,5.000],[0.00000000,0.26480762,0.96430126,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.364,1.353,6.000],[0.00000000,0.26480762,0.96430126,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.364,1.353,15.000],[0.00000000,0.26480762,0.96430126,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_650()
    MoveL [[98.752,42.430,6.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.752,42.430,5.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.752,42.430,0.000],[0.00000000,0.23763948,0.97135343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[102.078,37.624,-3.653],[0.00000000,0.23975931,0.97083236,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.289,35.841,-5.000],[0.00000000,0.24114401,0.97048934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.275,29.974,-5.000],[0.00000000,0.24569826,0.96934636,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.709,21.697,-5.000],[0.00000000,0.25286065,0.96750271,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.380,12.792,-5.000],[0.00000000,0.25915712,0.96583518,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.044,6.883,-5.000],[0.00000000,0.25973553,0.96567979,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.288,3.262,-2.338],[0.00000000,0.26008988,0.96558441,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.285,0.100,0.000],[0.00000000,0.25807036,0.96612613,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.285,0.100,5.000],[0.00000000,0.25807036,0.96612613,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.285,0.100,6.000],[0.00000000,0.25807036,0.96612613,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.285,0.100,15.000],[0.00000000,0.25807036,0.96612613,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_651()
    MoveL [[138.733,0.100,6.000],[0.00000000,0.84336587,0.53733975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.733,0.100,5.000],[0.00000000,0.84336587,0.53733975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.733,0.100,0.000],[0.00000000,0.84336587,0.53733975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.517,4.492,-2.748],[0.00000000,0.84398979,0.53635924,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.356,8.091,-5.000],[0.00000000,0.84478000,0.53511378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.224,11.064,-5.000],[0.00000000,0.84543121,0.53408432,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.945,18.311,-5.000],[0.00000000,0.84692509,0.53171223,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.680,26.232,-5.000],[0.00000000,0.84817041,0.52972346,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.430,34.827,-5.000],[0.00000000,0.84922445,0.52803203,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.249,41.941,-5.000],[0.00000000,0.84976313,0.52716471,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.195,44.095,-3.653],[0.00000000,0.84992607,0.52690196,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.056,49.938,0.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.056,49.938,5.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.056,49.938,6.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.056,49.938,15.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_652()
    MoveL [[132.836,0.100,6.000],[0.00000000,0.84334557,0.53737161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.836,0.100,5.000],[0.00000000,0.84334557,0.53737161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.836,0.100,0.000],[0.00000000,0.84334557,0.53737161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.633,4.208,-2.571],[0.00000000,0.84397952,0.53637540,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.460,8.091,-5.000],[0.00000000,0.84483270,0.53503057,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.338,10.820,-5.000],[0.00000000,0.84543100,0.53408466,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.058,18.100,-5.000],[0.00000000,0.84692497,0.53171242,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.792,26.048,-5.000],[0.00000000,0.84817034,0.52972358,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.542,34.667,-5.000],[0.00000000,0.84922441,0.52803211,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.360,41.801,-5.000],[0.00000000,0.84976345,0.52716418,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.305,43.955,-3.653],[0.00000000,0.84992606,0.52690198,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.167,49.798,0.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.167,49.798,5.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.167,49.798,6.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.167,49.798,15.000],[0.00000000,0.85014273,0.52655231,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_653()
    MoveL [[249.153,26.654,6.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.153,26.654,5.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.153,26.654,0.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[247.109,32.130,-3.653],[0.00000000,0.75410107,0.65675839,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.394,34.163,-5.000],[0.00000000,0.75676716,0.65368453,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.754,38.826,-5.000],[0.00000000,0.76283601,0.64659201,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.490,46.054,-5.000],[0.00000000,0.77327693,0.63406844,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.318,53.813,-5.000],[0.00000000,0.78237005,0.62281386,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.239,62.100,-5.000],[0.00000000,0.79034263,0.61266511,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.729,68.812,-5.000],[0.00000000,0.79447743,0.60729368,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.256,70.914,-3.653],[0.00000000,0.79576498,0.60560557,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.036,76.631,0.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.036,76.631,5.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.036,76.631,6.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.036,76.631,15.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_654()
    MoveL [[243.634,24.594,6.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[243.634,24.594,5.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[243.634,24.594,0.000],[0.00000000,0.75096989,0.66033645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.591,30.070,-3.653],[0.00000000,0.75409817,0.65676172,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.876,32.103,-5.000],[0.00000000,0.75668476,0.65377992,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.163,36.971,-5.000],[0.00000000,0.76283116,0.64659773,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.841,44.382,-5.000],[0.00000000,0.77327357,0.63407254,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.623,52.304,-5.000],[0.00000000,0.78236770,0.62281682,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.508,60.738,-5.000],[0.00000000,0.79034095,0.61266727,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.968,67.583,-5.000],[0.00000000,0.79449563,0.60726987,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.494,69.686,-3.653],[0.00000000,0.79576428,0.60560648,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.275,75.402,0.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.275,75.402,5.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.275,75.402,6.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.275,75.402,15.000],[0.00000000,0.79746278,0.60336814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_655()
    MoveL [[210.679,157.370,6.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.679,157.370,5.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.679,157.370,0.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.286,163.202,-3.653],[0.00000000,0.83873239,0.54454383,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.145,165.353,-5.000],[0.00000000,0.83892704,0.54424389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.829,170.160,-5.000],[0.00000000,0.83936188,0.54357302,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.371,177.485,-5.000],[0.00000000,0.84013856,0.54237183,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.039,183.026,-5.000],[0.00000000,0.84052722,0.54176932,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.910,185.178,-3.653],[0.00000000,0.84067799,0.54153534,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.568,191.013,0.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.568,191.013,5.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.568,191.013,6.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.568,191.013,15.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_656()
    MoveL [[216.556,157.766,6.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.556,157.766,5.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.556,157.766,0.000],[0.00000000,0.83851124,0.54488431,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.164,163.598,-3.653],[0.00000000,0.83873241,0.54454380,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.023,165.748,-5.000],[0.00000000,0.83892758,0.54424306,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.708,170.537,-5.000],[0.00000000,0.83936191,0.54357298,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.250,177.846,-5.000],[0.00000000,0.84013858,0.54237180,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.919,183.371,-5.000],[0.00000000,0.84052693,0.54176977,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.790,185.522,-3.653],[0.00000000,0.84067799,0.54153533,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.448,191.357,0.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.448,191.357,5.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.448,191.357,6.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.448,191.357,15.000],[0.00000000,0.84084905,0.54126969,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_657()
    MoveL [[143.435,178.914,6.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.435,178.914,5.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.435,178.914,0.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.872,184.167,-3.653],[0.00000000,0.72197536,0.69191876,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.970,186.124,-5.000],[0.00000000,0.72604997,0.68764195,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.542,189.220,-5.000],[0.00000000,0.73244500,0.68082621,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.220,194.823,-5.000],[0.00000000,0.74461588,0.66749321,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.907,200.973,-5.000],[0.00000000,0.75486258,0.65588299,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.606,207.668,-5.000],[0.00000000,0.76358647,0.64570559,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.968,212.851,-5.000],[0.00000000,0.76775730,0.64074076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.318,214.906,-3.653],[0.00000000,0.76940184,0.63876507,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.620,220.499,0.000],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.620,220.499,5.000],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.620,220.499,6.000],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.620,220.499,15.000],[0.00000000,0.77119984,0.63659313,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_658()
    MoveL [[138.141,176.330,6.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.141,176.330,5.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.141,176.330,0.000],[0.00000000,0.71814764,0.69589077,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.578,181.583,-3.653],[0.00000000,0.72196863,0.69192578,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.676,183.540,-5.000],[0.00000000,0.72586756,0.68783449,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.144,186.863,-5.000],[0.00000000,0.73243424,0.68083778,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.740,192.662,-5.000],[0.00000000,0.74460922,0.66750064,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.363,198.982,-5.000],[0.00000000,0.75485834,0.65588786,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.011,205.825,-5.000],[0.00000000,0.76358370,0.64570886,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.331,211.139,-5.000],[0.00000000,0.76778503,0.64070753,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.682,213.194,-3.653],[0.00000000,0.76940074,0.63876639,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.983,218.787,0.000],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.983,218.787,5.000],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.983,218.787,6.000],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.983,218.787,15.000],[0.00000000,0.77119984,0.63659313,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_659()
    MoveL [[127.493,214.843,6.000],[0.00000000,0.76973938,0.63835828,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.493,214.843,5.000],[0.00000000,0.76973938,0.63835828,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.493,214.843,0.000],[0.00000000,0.76973938,0.63835828,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.856,210.267,-3.653],[0.00000000,0.76542210,0.64352856,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[122.857,208.938,-4.693],[0.00000000,0.75300126,0.65801908,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[122.581,208.531,-5.000],[0.00000000,0.74873971,0.66286413,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[121.856,207.461,-5.000],[0.00000000,0.73739934,0.67545703,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[120.858,205.836,-5.000],[0.00000000,0.72308332,0.69076082,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[119.863,204.063,-5.000],[0.00000000,0.70996066,0.70424134,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.874,202.144,-5.000],[0.00000000,0.69793195,0.71616408,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.892,200.078,-5.000],[0.00000000,0.68689811,0.72675373,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.919,197.866,-5.000],[0.00000000,0.67676452,0.73619956,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.955,195.510,-5.000],[0.00000000,0.66535246,0.74652937,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.804,192.387,-5.000],[0.00000000,0.65896747,0.75217144,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.059,190.365,-3.653],[0.00000000,0.65480815,0.75579514,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.154,184.839,0.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[112.154,184.839,5.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.154,184.839,6.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.154,184.839,15.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_660()
    MoveL [[122.881,218.508,6.000],[0.00000000,0.76973938,0.63835828,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.881,218.508,5.000],[0.00000000,0.76973938,0.63835828,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.881,218.508,0.000],[0.00000000,0.76973938,0.63835828,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.244,213.933,-3.653],[0.00000000,0.76544233,0.64350450,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.060,212.357,-4.885],[0.00000000,0.75303734,0.65797778,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[117.957,212.205,-5.000],[0.00000000,0.75165871,0.65955226,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[116.905,210.652,-5.000],[0.00000000,0.73742691,0.67542694,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[115.777,208.817,-5.000],[0.00000000,0.72310428,0.69073888,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.674,206.852,-5.000],[0.00000000,0.70997658,0.70422528,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.594,204.755,-5.000],[0.00000000,0.69794408,0.71615226,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.535,202.527,-5.000],[0.00000000,0.68690738,0.72674497,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.496,200.166,-5.000],[0.00000000,0.67677164,0.73619301,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.476,197.673,-5.000],[0.00000000,0.66536401,0.74651908,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.236,194.307,-5.000],[0.00000000,0.65879035,0.75232658,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.491,192.285,-3.653],[0.00000000,0.65481668,0.75578774,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.585,186.759,0.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[106.585,186.759,5.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.585,186.759,6.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[106.585,186.759,15.000],[0.00000000,0.65084313,0.75921223,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_661()
    MoveL [[188.860,241.989,6.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.860,241.989,5.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.860,241.989,0.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.288,236.159,-3.653],[0.00000000,0.48658529,0.87363308,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.427,234.009,-5.000],[0.00000000,0.48834694,0.87264957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.689,229.952,-5.000],[0.00000000,0.49166504,0.87078441,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.035,223.043,-5.000],[0.00000000,0.49746883,0.86748185,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.324,215.436,-5.000],[0.00000000,0.50224917,0.86472295,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.495,209.285,-5.000],[0.00000000,0.50456344,0.86337462,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.555,207.131,-3.653],[0.00000000,0.50537309,0.86290094,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.693,201.287,0.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.693,201.287,5.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.693,201.287,6.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.693,201.287,15.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_662()
    MoveL [[194.735,242.420,6.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.735,242.420,5.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.735,242.420,0.000],[0.00000000,0.48470161,0.87467957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.162,236.591,-3.653],[0.00000000,0.48658379,0.87363392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.302,234.440,-5.000],[0.00000000,0.48831834,0.87266557,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.571,230.287,-5.000],[0.00000000,0.49166275,0.87078571,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.920,223.300,-5.000],[0.00000000,0.49746758,0.86748257,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.211,215.628,-5.000],[0.00000000,0.50224845,0.86472337,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.384,209.423,-5.000],[0.00000000,0.50456832,0.86337177,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.445,207.269,-3.653],[0.00000000,0.50537282,0.86290110,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.582,201.426,0.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.582,201.426,5.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.582,201.426,6.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.582,201.426,15.000],[0.00000000,0.50632680,0.86234168,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_663()
    MoveL [[215.464,210.886,6.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.464,210.886,5.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.464,210.886,0.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.314,205.103,-3.653],[0.00000000,0.45044098,0.89280621,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.648,202.974,-5.000],[0.00000000,0.44797623,0.89404546,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.305,198.789,-5.000],[0.00000000,0.44312067,0.89646198,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.325,193.138,-5.000],[0.00000000,0.43156842,0.90208020,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.372,188.155,-5.000],[0.00000000,0.41689384,0.90895518,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.923,185.940,-5.000],[0.00000000,0.41003765,0.91206860,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.442,183.848,-3.653],[0.00000000,0.40354414,0.91496018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.977,178.208,0.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.977,178.208,5.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.977,178.208,6.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.977,178.208,15.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_664()
    MoveL [[209.636,210.030,6.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.636,210.030,5.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.636,210.030,0.000],[0.00000000,0.45263419,0.89169630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.486,204.247,-3.653],[0.00000000,0.45043883,0.89280729,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.820,202.118,-5.000],[0.00000000,0.44801892,0.89402408,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.496,197.812,-5.000],[0.00000000,0.44311450,0.89646503,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.543,192.014,-5.000],[0.00000000,0.43155640,0.90208596,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.629,186.846,-5.000],[0.00000000,0.41686850,0.90896680,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.238,184.393,-5.000],[0.00000000,0.40967790,0.91223025,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.758,182.302,-3.653],[0.00000000,0.40352674,0.91496785,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.293,176.662,0.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[216.293,176.662,5.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.293,176.662,6.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[216.293,176.662,15.000],[0.00000000,0.39845574,0.91718756,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_665()
    MoveL [[199.669,152.432,6.000],[0.00000000,0.55292018,0.83323422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.669,152.432,5.000],[0.00000000,0.55292018,0.83323422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.669,152.432,0.000],[0.00000000,0.55292018,0.83323422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.191,148.729,-3.653],[0.00000000,0.54793797,0.83651896,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.891,147.403,-5.000],[0.00000000,0.53489971,0.84491556,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[206.125,147.220,-5.000],[0.00000000,0.53308791,0.84605986,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[208.162,145.779,-5.000],[0.00000000,0.51348221,0.85810024,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.303,144.406,-5.000],[0.00000000,0.49425300,0.86931811,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.548,143.101,-5.000],[0.00000000,0.47547726,0.87972801,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.898,141.864,-5.000],[0.00000000,0.45721789,0.88935471,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.355,140.696,-5.000],[0.00000000,0.43952401,0.89823084,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.917,139.596,-5.000],[0.00000000,0.42243170,0.90639476,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[220.576,139.342,-5.000],[0.00000000,0.41935989,0.90782007,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[222.586,138.566,-3.653],[0.00000000,0.40995181,0.91210718,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.076,136.560,0.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.076,136.560,5.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.076,136.560,6.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.076,136.560,15.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_666()
    MoveL [[195.937,147.875,6.000],[0.00000000,0.55292018,0.83323422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.937,147.875,5.000],[0.00000000,0.55292018,0.83323422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.937,147.875,0.000],[0.00000000,0.55292018,0.83323422,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.459,144.171,-3.653],[0.00000000,0.54794163,0.83651657,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.158,142.846,-5.000],[0.00000000,0.53624488,0.84406245,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[202.613,142.491,-5.000],[0.00000000,0.53309553,0.84605506,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[204.871,140.894,-5.000],[0.00000000,0.51349028,0.85809541,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.233,139.379,-5.000],[0.00000000,0.49426126,0.86931341,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.696,137.947,-5.000],[0.00000000,0.47548548,0.87972357,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.262,136.596,-5.000],[0.00000000,0.45722589,0.88935060,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.929,135.328,-5.000],[0.00000000,0.43953165,0.89822710,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.696,134.140,-5.000],[0.00000000,0.42243889,0.90639141,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[218.554,133.809,-5.000],[0.00000000,0.41871512,0.90811764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[220.564,133.034,-3.653],[0.00000000,0.40995528,0.91210562,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.054,131.027,0.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[226.054,131.027,5.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.054,131.027,6.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[226.054,131.027,15.000],[0.00000000,0.40587267,0.91392963,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_667()
    MoveL [[238.356,129.377,6.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.356,129.377,5.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[238.356,129.377,0.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[232.844,131.323,-3.653],[0.00000000,0.39680413,0.91790331,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.800,132.004,-5.000],[0.00000000,0.38648967,0.92229373,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[230.589,132.075,-5.000],[0.00000000,0.38541981,0.92274133,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[228.141,132.805,-5.000],[0.00000000,0.36854075,0.92961159,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.678,134.193,-5.000],[0.00000000,0.34854719,0.93729123,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.464,135.480,-5.000],[0.00000000,0.32955083,0.94413783,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.505,136.661,-5.000],[0.00000000,0.31396629,0.94943413,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.807,137.734,-5.000],[0.00000000,0.30098028,0.95363036,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.514,138.451,-5.000],[0.00000000,0.29460336,0.95561962,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.373,138.695,-3.653],[0.00000000,0.29243062,0.95628674,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.559,139.294,0.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.559,139.294,5.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.559,139.294,6.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.559,139.294,15.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_668()
    MoveL [[240.317,134.932,6.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.317,134.932,5.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[240.317,134.932,0.000],[0.00000000,0.40083805,0.91614893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[234.806,136.877,-3.653],[0.00000000,0.39681450,0.91789882,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.761,137.559,-5.000],[0.00000000,0.38730972,0.92194966,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[232.360,137.693,-5.000],[0.00000000,0.38543745,0.92273397,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[229.743,138.473,-5.000],[0.00000000,0.36856528,0.92960187,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.994,139.935,-5.000],[0.00000000,0.34857369,0.93728138,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.549,141.270,-5.000],[0.00000000,0.32956503,0.94413288,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.400,142.484,-5.000],[0.00000000,0.31397429,0.94943149,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.544,143.578,-5.000],[0.00000000,0.30098499,0.95362888,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.118,144.311,-5.000],[0.00000000,0.29457196,0.95562930,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.977,144.555,-3.653],[0.00000000,0.29243239,0.95628620,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.162,145.153,0.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.162,145.153,5.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.162,145.153,6.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.162,145.153,15.000],[0.00000000,0.28981133,0.95708380,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_669()
    MoveL [[172.794,105.596,6.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.794,105.596,5.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[172.794,105.596,0.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[167.419,107.891,-3.653],[0.00000000,0.42535544,0.90502638,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.420,108.696,-5.000],[0.00000000,0.41646617,0.90915121,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[164.394,109.110,-5.000],[0.00000000,0.41188770,0.91123461,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[161.193,110.257,-5.000],[0.00000000,0.39479032,0.91877125,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.816,111.332,-5.000],[0.00000000,0.37881435,0.92547268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.264,112.334,-5.000],[0.00000000,0.36389341,0.93144060,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.537,113.261,-5.000],[0.00000000,0.34995874,0.93676512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[148.740,113.654,-5.000],[0.00000000,0.34539041,0.93845909,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[146.635,114.114,-3.653],[0.00000000,0.34002758,0.94041546,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.909,115.285,0.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.909,115.285,5.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.909,115.285,6.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.909,115.285,15.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_670()
    MoveL [[175.107,111.014,6.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.107,111.014,5.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.107,111.014,0.000],[0.00000000,0.42999610,0.90283074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[169.731,113.309,-3.653],[0.00000000,0.42536150,0.90502353,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.733,114.114,-5.000],[0.00000000,0.41707953,0.90886999,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[166.487,114.616,-5.000],[0.00000000,0.41189885,0.91122958,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[163.079,115.838,-5.000],[0.00000000,0.39479961,0.91876725,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.508,116.975,-5.000],[0.00000000,0.37882206,0.92546953,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.774,118.028,-5.000],[0.00000000,0.36389979,0.93143811,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.876,118.998,-5.000],[0.00000000,0.34996399,0.93676315,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.920,119.425,-5.000],[0.00000000,0.34518402,0.93853502,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.815,119.886,-3.653],[0.00000000,0.34002996,0.94041460,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.088,121.056,0.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.088,121.056,5.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.088,121.056,6.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.088,121.056,15.000],[0.00000000,0.33683011,0.94156544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_671()
    MoveL [[116.877,87.411,6.000],[0.00000000,0.53779574,0.84307517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.877,87.411,5.000],[0.00000000,0.53779574,0.84307517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.877,87.411,0.000],[0.00000000,0.53779574,0.84307517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[116.583,81.573,-3.653],[0.00000000,0.53708125,0.84353052,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.482,79.421,-5.000],[0.00000000,0.53643060,0.84394444,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.288,75.276,-5.000],[0.00000000,0.53517689,0.84474002,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.995,68.184,-5.000],[0.00000000,0.53303601,0.84609255,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.704,60.297,-5.000],[0.00000000,0.53130832,0.84717853,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.416,51.614,-5.000],[0.00000000,0.52988456,0.84806978,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.196,44.289,-5.000],[0.00000000,0.52916493,0.84851899,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.131,42.135,-3.653],[0.00000000,0.52895326,0.84865096,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.963,36.292,0.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[114.963,36.292,5.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[114.963,36.292,6.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[114.963,36.292,15.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_672()
    MoveL [[122.761,87.114,6.000],[0.00000000,0.53779574,0.84307517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.761,87.114,5.000],[0.00000000,0.53779574,0.84307517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.761,87.114,0.000],[0.00000000,0.53779574,0.84307517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.467,81.277,-3.653],[0.00000000,0.53708099,0.84353068,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.366,79.124,-5.000],[0.00000000,0.53642640,0.84394710,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.173,75.017,-5.000],[0.00000000,0.53517651,0.84474026,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.881,67.955,-5.000],[0.00000000,0.53303582,0.84609267,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.591,60.092,-5.000],[0.00000000,0.53130822,0.84717860,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.304,51.429,-5.000],[0.00000000,0.52988450,0.84806982,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.084,44.119,-5.000],[0.00000000,0.52916526,0.84851878,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.019,41.965,-3.653],[0.00000000,0.52895324,0.84865097,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.851,36.123,0.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[120.851,36.123,5.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.851,36.123,6.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[120.851,36.123,15.000],[0.00000000,0.52866882,0.84882818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_673()
    MoveL [[116.265,78.364,6.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.265,78.364,5.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.265,78.364,0.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[111.976,82.336,-3.653],[0.00000000,0.58152177,0.81353084,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.421,83.827,-5.000],[0.00000000,0.58783986,0.80897732,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[109.367,84.838,-5.000],[0.00000000,0.59210168,0.80586327,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[106.888,87.387,-5.000],[0.00000000,0.60637367,0.79517983,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.541,89.982,-5.000],[0.00000000,0.62086243,0.78391954,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.325,92.624,-5.000],[0.00000000,0.63552361,0.77208143,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.238,95.313,-5.000],[0.00000000,0.65030762,0.75967098,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.282,98.049,-5.000],[0.00000000,0.66516010,0.74670078,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.455,100.833,-5.000],[0.00000000,0.68002276,0.73319100,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[95.865,101.816,-5.000],[0.00000000,0.68389480,0.72958064,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[94.756,103.663,-3.653],[0.00000000,0.69112215,0.72273797,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.852,108.736,0.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.852,108.736,5.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.852,108.736,6.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.852,108.736,15.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_674()
    MoveL [[112.262,74.042,6.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.262,74.042,5.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.262,74.042,0.000],[0.00000000,0.57802964,0.81601577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[107.974,78.014,-3.653],[0.00000000,0.58152331,0.81352974,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.418,79.505,-5.000],[0.00000000,0.58750627,0.80921962,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[105.217,80.657,-5.000],[0.00000000,0.59210475,0.80586101,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[102.592,83.357,-5.000],[0.00000000,0.60637672,0.79517751,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.100,86.112,-5.000],[0.00000000,0.62086539,0.78391719,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.741,88.925,-5.000],[0.00000000,0.63552643,0.77207911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.515,91.794,-5.000],[0.00000000,0.65031022,0.75966876,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.423,94.719,-5.000],[0.00000000,0.66516241,0.74669871,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.466,97.700,-5.000],[0.00000000,0.68002474,0.73318916,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[90.753,98.889,-5.000],[0.00000000,0.68438901,0.72911706,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[89.644,100.737,-3.653],[0.00000000,0.69112304,0.72273712,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.740,105.809,0.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.740,105.809,5.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.740,105.809,6.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.740,105.809,15.000],[0.00000000,0.69481283,0.71919060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_675()
    MoveL [[121.605,118.874,6.000],[0.00000000,0.80692456,0.59065451,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.605,118.874,5.000],[0.00000000,0.80692456,0.59065451,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.605,118.874,0.000],[0.00000000,0.80692456,0.59065451,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.768,122.978,-3.653],[0.00000000,0.81069481,0.58546898,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.341,124.451,-5.000],[0.00000000,0.82090820,0.57106017,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[127.394,124.501,-5.000],[0.00000000,0.82125104,0.57056702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[129.197,126.035,-5.000],[0.00000000,0.83390752,0.55190420,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.177,127.580,-5.000],[0.00000000,0.84497737,0.53480206,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.334,129.132,-5.000],[0.00000000,0.85469317,0.51913349,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.667,130.690,-5.000],[0.00000000,0.86325335,0.50477088,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.177,132.252,-5.000],[0.00000000,0.87082588,0.49159159,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.863,133.818,-5.000],[0.00000000,0.87755230,0.47948092,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.724,135.386,-5.000],[0.00000000,0.88487684,0.46582505,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.971,138.527,-5.000],[0.00000000,0.89361537,0.44883358,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.952,140.782,-5.000],[0.00000000,0.89831215,0.43935781,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.916,141.670,-3.653],[0.00000000,0.90013570,0.43560960,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.283,143.983,0.000],[0.00000000,0.90209678,0.43153378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[162.283,143.983,5.000],[0.00000000,0.90209678,0.43153378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.283,143.983,6.000],[0.00000000,0.90209678,0.43153378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.283,143.983,15.000],[0.00000000,0.90209678,0.43153378,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_676()
    MoveL [[117.470,123.069,6.000],[0.00000000,0.98930456,0.14586461,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.470,123.069,5.000],[0.00000000,0.98930456,0.14586461,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.470,123.069,0.000],[0.00000000,0.98930456,0.14586461,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.632,127.172,-3.653],[0.00000000,0.99021661,0.13953873,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.205,128.646,-5.000],[0.00000000,0.99227157,0.12408518,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[123.473,128.897,-5.000],[0.00000000,0.99259779,0.12144803,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[125.478,130.604,-5.000],[0.00000000,0.99508469,0.09902760,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.647,132.295,-5.000],[0.00000000,0.99689600,0.07872970,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.980,133.974,-5.000],[0.00000000,0.99817830,0.06033306,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.477,135.641,-5.000],[0.00000000,0.99904767,0.04363190,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.138,137.298,-5.000],[0.00000000,0.99959553,0.02843909,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.965,138.946,-5.000],[0.00000000,0.99989361,0.01458692,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.957,140.586,-5.000],[0.00000000,0.99999959,-0.00090428,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.438,143.845,-5.000],[0.00000000,0.99979982,-0.02000783,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.621,146.191,-5.000],[0.00000000,0.99952850,-0.03070461,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.584,147.080,-3.653],[0.00000000,0.99939586,-0.03475506,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.952,149.393,0.000],[0.00000000,0.99922823,-0.03928041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[159.952,149.393,5.000],[0.00000000,0.99922823,-0.03928041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[159.952,149.393,6.000],[0.00000000,0.99922823,-0.03928041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[159.952,149.393,15.000],[0.00000000,0.99922823,-0.03928041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_677()
    MoveL [[149.426,145.639,6.000],[0.00000000,0.99975890,0.02195766,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.426,145.639,5.000],[0.00000000,0.99975890,0.02195766,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.426,145.639,0.000],[0.00000000,0.99975890,0.02195766,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.141,148.137,-3.653],[0.00000000,0.99983603,0.01810812,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[142.994,148.701,-4.452],[0.00000000,0.99997893,0.00649078,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[142.220,149.112,-5.000],[0.00000000,0.99999091,-0.00426414,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[141.870,149.298,-5.000],[0.00000000,0.99995836,-0.00912572,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[140.769,149.927,-5.000],[0.00000000,0.99969027,-0.02488704,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[139.692,150.590,-5.000],[0.00000000,0.99916898,-0.04075957,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[138.638,151.284,-5.000],[0.00000000,0.99839080,-0.05670817,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[137.609,152.011,-5.000],[0.00000000,0.99735410,-0.07269663,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[136.604,152.770,-5.000],[0.00000000,0.99605945,-0.08868810,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[135.624,153.562,-5.000],[0.00000000,0.99450958,-0.10464560,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[134.669,154.385,-5.000],[0.00000000,0.99270938,-0.12053250,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[133.738,155.240,-5.000],[0.00000000,0.99066582,-0.13631298,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[132.833,156.126,-5.000],[0.00000000,0.98838779,-0.15195252,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[131.953,157.043,-5.000],[0.00000000,0.98588596,-0.16741827,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[131.099,157.992,-5.000],[0.00000000,0.98317253,-0.18267946,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[130.270,158.971,-5.000],[0.00000000,0.98026102,-0.19770769,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[129.467,159.980,-5.000],[0.00000000,0.97716603,-0.21247716,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[128.689,161.020,-5.000],[0.00000000,0.97390295,-0.22696484,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[127.937,162.090,-5.000],[0.00000000,0.97048771,-0.24115060,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[127.211,163.189,-5.000],[0.00000000,0.96693651,-0.25501723,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[126.940,163.627,-5.000],[0.00000000,0.96553744,-0.26026421,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[126.510,164.318,-4.491],[0.00000000,0.96326563,-0.26855042,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[125.835,165.477,-3.653],[0.00000000,0.96043513,-0.27850378,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[122.961,170.567,0.000],[0.00000000,0.95947941,-0.28177875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.961,170.567,5.000],[0.00000000,0.95947941,-0.28177875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.961,170.567,6.000],[0.00000000,0.95947941,-0.28177875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.961,170.567,15.000],[0.00000000,0.95947941,-0.28177875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_678()
    MoveL [[151.943,150.965,6.000],[0.00000000,0.89448272,-0.44710251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.943,150.965,5.000],[0.00000000,0.89448272,-0.44710251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.943,150.965,0.000],[0.00000000,0.89448272,-0.44710251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.659,153.463,-3.653],[0.00000000,0.89275543,-0.45054161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[145.675,153.947,-4.338],[0.00000000,0.88746150,-0.46088185,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[144.740,154.443,-5.000],[0.00000000,0.88036180,-0.47430276,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[144.713,154.457,-5.000],[0.00000000,0.88015591,-0.47468472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[143.774,154.994,-5.000],[0.00000000,0.87256377,-0.48850022,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[142.856,155.558,-5.000],[0.00000000,0.86469576,-0.50229596,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[141.959,156.149,-5.000],[0.00000000,0.85656501,-0.51603913,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[141.084,156.768,-5.000],[0.00000000,0.84818698,-0.52969693,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[140.230,157.413,-5.000],[0.00000000,0.83957938,-0.54323702,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[139.397,158.085,-5.000],[0.00000000,0.83076189,-0.55662796,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[138.585,158.786,-5.000],[0.00000000,0.82175593,-0.56983961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[137.792,159.514,-5.000],[0.00000000,0.81258440,-0.58284355,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[137.020,160.269,-5.000],[0.00000000,0.80327127,-0.59561336,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[136.268,161.054,-5.000],[0.00000000,0.79384130,-0.60812498,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[135.536,161.866,-5.000],[0.00000000,0.78431967,-0.62035688,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[134.824,162.708,-5.000],[0.00000000,0.77473160,-0.63229025,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[134.131,163.578,-5.000],[0.00000000,0.76510203,-0.64390907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[133.458,164.478,-5.000],[0.00000000,0.75545532,-0.65520017,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[132.805,165.407,-5.000],[0.00000000,0.74581496,-0.66615317,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[132.172,166.366,-5.000],[0.00000000,0.73620332,-0.67676042,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[132.073,166.525,-5.000],[0.00000000,0.73467023,-0.67842439,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[131.558,167.354,-4.390],[0.00000000,0.72664146,-0.68701688,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[130.965,168.373,-3.653],[0.00000000,0.71949512,-0.69449749,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[128.091,173.463,0.000],[0.00000000,0.71712336,-0.69694626,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[128.091,173.463,5.000],[0.00000000,0.71712336,-0.69694626,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.091,173.463,6.000],[0.00000000,0.71712336,-0.69694626,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.091,173.463,15.000],[0.00000000,0.71712336,-0.69694626,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_679()
    MoveL [[8.192,176.747,6.000],[0.00000000,0.69343311,-0.72052101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.192,176.747,5.000],[0.00000000,0.69343311,-0.72052101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.192,176.747,0.000],[0.00000000,0.69343311,-0.72052101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[10.719,171.476,-3.653],[0.00000000,0.69675059,-0.71731347,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.687,169.551,-5.000],[0.00000000,0.70099538,-0.71316582,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.214,166.512,-5.000],[0.00000000,0.70764441,-0.70656875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.678,162.089,-5.000],[0.00000000,0.72182692,-0.69207362,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.902,160.079,-5.000],[0.00000000,0.73344207,-0.67975196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.121,158.202,-5.000],[0.00000000,0.74394393,-0.66824204,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.337,156.458,-5.000],[0.00000000,0.75554742,-0.65509396,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.553,154.846,-5.000],[0.00000000,0.76838940,-0.63998260,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[21.561,153.622,-5.000],[0.00000000,0.78017549,-0.62556071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[21.772,153.365,-4.792],[0.00000000,0.78261296,-0.62250860,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[22.996,152.015,-3.653],[0.00000000,0.79405512,-0.60784576,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.034,147.790,0.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.034,147.790,5.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.034,147.790,6.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.034,147.790,15.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_680()
    MoveL [[13.503,179.294,6.000],[0.00000000,0.69343311,-0.72052101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.503,179.294,5.000],[0.00000000,0.69343311,-0.72052101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.503,179.294,0.000],[0.00000000,0.69343311,-0.72052101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.031,174.024,-3.653],[0.00000000,0.69674359,-0.71732027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.998,172.098,-5.000],[0.00000000,0.70116463,-0.71299941,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.423,169.263,-5.000],[0.00000000,0.70762518,-0.70658800,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.751,165.083,-5.000],[0.00000000,0.72181004,-0.69209123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.890,163.213,-5.000],[0.00000000,0.73343084,-0.67976408,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.009,161.490,-5.000],[0.00000000,0.74392855,-0.66825917,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[24.107,159.915,-5.000],[0.00000000,0.75552618,-0.65511846,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[25.183,158.489,-5.000],[0.00000000,0.76835988,-0.64001804,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[25.830,157.702,-5.000],[0.00000000,0.77716473,-0.62929722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[26.233,157.212,-4.604],[0.00000000,0.78257179,-0.62256035,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[27.254,156.085,-3.653],[0.00000000,0.79403141,-0.60787673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[31.293,151.860,0.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.293,151.860,5.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.293,151.860,6.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.293,151.860,15.000],[0.00000000,0.79805164,-0.60258907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_681()
    MoveL [[70.005,127.509,6.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.005,127.509,5.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.005,127.509,0.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.818,123.079,-3.653],[0.00000000,0.78609972,-0.61809969,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.265,121.482,-5.000],[0.00000000,0.78884360,-0.61459399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.737,116.551,-5.000],[0.00000000,0.79722071,-0.60368795,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.370,109.893,-5.000],[0.00000000,0.81029850,-0.58601735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.134,104.564,-5.000],[0.00000000,0.81710482,-0.57648913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.716,103.101,-3.653],[0.00000000,0.81895363,-0.57385970,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.081,99.213,0.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[98.081,99.213,5.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.081,99.213,6.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.081,99.213,15.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_682()
    MoveL [[74.469,131.351,6.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.469,131.351,5.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[74.469,131.351,0.000],[0.00000000,0.78207547,-0.62318373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.282,126.921,-3.653],[0.00000000,0.78610426,-0.61809392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.730,125.325,-5.000],[0.00000000,0.78894385,-0.61446530,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.004,120.613,-5.000],[0.00000000,0.79722820,-0.60367806,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.454,114.138,-5.000],[0.00000000,0.81030353,-0.58601040,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.052,108.962,-5.000],[0.00000000,0.81706452,-0.57654624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.634,107.499,-3.653],[0.00000000,0.81895565,-0.57385682,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.999,103.612,0.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[101.999,103.612,5.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.999,103.612,6.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.999,103.612,15.000],[0.00000000,0.82161884,-0.57003726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_683()
    MoveL [[129.946,41.122,6.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.946,41.122,5.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.946,41.122,0.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.600,35.516,-3.653],[0.00000000,0.91989846,-0.39215663,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.179,33.441,-5.000],[0.00000000,0.91664590,-0.39970025,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[132.356,32.803,-5.000],[0.00000000,0.91563429,-0.40201226,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[133.079,29.898,-5.000],[0.00000000,0.90905967,-0.41666594,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.423,23.519,-5.000],[0.00000000,0.90086477,-0.43409983,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.625,16.386,-5.000],[0.00000000,0.89265680,-0.45073700,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.682,8.504,-5.000],[0.00000000,0.88573423,-0.46419271,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[136.730,8.055,-5.000],[0.00000000,0.88556693,-0.46451181,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[137.579,0.100,0.000],[0.00000000,0.88258798,-0.47014728,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.579,0.100,5.000],[0.00000000,0.88258798,-0.47014728,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.579,0.100,6.000],[0.00000000,0.88258798,-0.47014728,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.579,0.100,15.000],[0.00000000,0.88258798,-0.47014728,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_684()
    MoveL [[135.596,42.790,6.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.596,42.790,5.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.596,42.790,0.000],[0.00000000,0.92137700,-0.38867008,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.250,37.184,-3.653],[0.00000000,0.91990093,-0.39215085,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.828,35.108,-5.000],[0.00000000,0.91683997,-0.39925490,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[138.053,34.303,-5.000],[0.00000000,0.91563864,-0.40200233,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[138.813,31.248,-5.000],[0.00000000,0.90906637,-0.41665134,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.211,24.610,-5.000],[0.00000000,0.90087257,-0.43408364,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.450,17.263,-5.000],[0.00000000,0.89266142,-0.45072785,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.531,9.202,-5.000],[0.00000000,0.88559290,-0.46446228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[142.652,8.055,-5.000],[0.00000000,0.88540860,-0.46481352,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[143.458,0.423,-0.203],[0.00000000,0.88417812,-0.46714993,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[143.497,0.100,0.000],[0.00000000,0.88604398,-0.46360120,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.497,0.100,5.000],[0.00000000,0.88604398,-0.46360120,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.497,0.100,6.000],[0.00000000,0.88604398,-0.46360120,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.497,0.100,15.000],[0.00000000,0.88604398,-0.46360120,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_685()
    MoveL [[128.685,24.784,6.000],[0.00000000,0.38034013,-0.92484668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.685,24.784,5.000],[0.00000000,0.38034013,-0.92484668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.685,24.784,0.000],[0.00000000,0.38034013,-0.92484668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.441,30.359,-3.653],[0.00000000,0.37762647,-0.92595802,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.112,32.407,-5.000],[0.00000000,0.37595630,-0.92663739,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.926,40.993,-5.000],[0.00000000,0.36894036,-0.92945307,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.461,50.911,-5.000],[0.00000000,0.35613735,-0.93443362,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.266,58.106,-5.000],[0.00000000,0.34783749,-0.93755484,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.048,60.114,-3.653],[0.00000000,0.34551651,-0.93841267,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.259,65.525,0.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.259,65.525,5.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.259,65.525,6.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.259,65.525,15.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_686()
    MoveL [[134.304,23.015,6.000],[0.00000000,0.38034013,-0.92484668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.304,23.015,5.000],[0.00000000,0.38034013,-0.92484668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.304,23.015,0.000],[0.00000000,0.38034013,-0.92484668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[136.059,28.591,-3.653],[0.00000000,0.37762755,-0.92595757,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.731,30.638,-5.000],[0.00000000,0.37593615,-0.92664557,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.500,39.089,-5.000],[0.00000000,0.36894302,-0.92945201,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.981,48.855,-5.000],[0.00000000,0.35614123,-0.93443214,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.719,55.878,-5.000],[0.00000000,0.34788419,-0.93753751,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.502,57.886,-3.653],[0.00000000,0.34551882,-0.93841182,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.712,63.297,0.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.712,63.297,5.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.712,63.297,6.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.712,63.297,15.000],[0.00000000,0.34172761,-0.93979904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_687()
    MoveL [[116.475,71.265,6.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.475,71.265,5.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[116.475,71.265,0.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[113.189,66.431,-3.653],[0.00000000,0.24690923,-0.96903861,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.016,64.623,-5.000],[0.00000000,0.26013601,-0.96557198,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[111.871,64.401,-5.000],[0.00000000,0.26176008,-0.96513298,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[110.595,62.250,-5.000],[0.00000000,0.28037623,-0.95989019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.359,59.978,-5.000],[0.00000000,0.29751936,-0.95471578,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.162,57.585,-5.000],[0.00000000,0.31331282,-0.94964998,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.003,55.071,-5.000],[0.00000000,0.32787444,-0.94472131,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.881,52.435,-5.000],[0.00000000,0.34436218,-0.93883688,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.747,46.800,-5.000],[0.00000000,0.36492938,-0.93103520,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.422,42.725,-5.000],[0.00000000,0.37558291,-0.92678880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.755,40.676,-3.653],[0.00000000,0.38092230,-0.92460705,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.067,35.080,0.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.067,35.080,5.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.067,35.080,6.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.067,35.080,15.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_688()
    MoveL [[121.347,67.953,6.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.347,67.953,5.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.347,67.953,0.000],[0.00000000,0.24175717,-0.97033678,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.061,63.119,-3.653],[0.00000000,0.24691966,-0.96903595,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.888,61.312,-5.000],[0.00000000,0.26164771,-0.96516345,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[116.877,61.296,-5.000],[0.00000000,0.26177905,-0.96512783,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[115.717,59.340,-5.000],[0.00000000,0.28039180,-0.95988564,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.582,57.253,-5.000],[0.00000000,0.29753207,-0.95471182,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.472,55.035,-5.000],[0.00000000,0.31332317,-0.94964656,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.389,52.685,-5.000],[0.00000000,0.32788286,-0.94471839,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.333,50.204,-5.000],[0.00000000,0.34437708,-0.93883141,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.306,44.850,-5.000],[0.00000000,0.36494787,-0.93102795,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.061,41.024,-5.000],[0.00000000,0.37536836,-0.92687572,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.395,38.974,-3.653],[0.00000000,0.38092969,-0.92460401,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.706,33.378,0.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.706,33.378,5.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.706,33.378,6.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.706,33.378,15.000],[0.00000000,0.38586256,-0.92255628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_689()
    MoveL [[111.227,53.587,6.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.227,53.587,5.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[111.227,53.587,0.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.462,52.620,-3.653],[0.00000000,0.32008882,-0.94738754,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.337,52.264,-5.000],[0.00000000,0.32008546,-0.94738867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.212,48.051,-5.000],[0.00000000,0.32004582,-0.94740206,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.087,47.695,-3.653],[0.00000000,0.32004247,-0.94740320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.322,46.729,0.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[70.322,46.729,5.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.322,46.729,6.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.322,46.729,15.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_690()
    MoveL [[110.252,59.397,6.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.252,59.397,5.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.252,59.397,0.000],[0.00000000,0.32011204,-0.94737969,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[104.488,58.430,-3.653],[0.00000000,0.32008882,-0.94738754,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.362,58.073,-5.000],[0.00000000,0.32008546,-0.94738867,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.239,53.861,-5.000],[0.00000000,0.32004582,-0.94740206,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.113,53.505,-3.653],[0.00000000,0.32004247,-0.94740320,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.349,52.539,0.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.349,52.539,5.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.349,52.539,6.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.349,52.539,15.000],[0.00000000,0.32001934,-0.94741101,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_691()
    MoveL [[86.895,160.700,6.000],[0.00000000,0.24614312,-0.96923349,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.895,160.700,5.000],[0.00000000,0.24614312,-0.96923349,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.895,160.700,0.000],[0.00000000,0.24614312,-0.96923349,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.740,160.770,-3.653],[0.00000000,0.24593284,-0.96928687,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.895,160.794,-5.000],[0.00000000,0.24557993,-0.96937634,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[95.924,160.805,-5.000],[0.00000000,0.24541138,-0.96941903,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[99.774,160.843,-5.000],[0.00000000,0.24488106,-0.96955313,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.291,160.883,-5.000],[0.00000000,0.24449923,-0.96964949,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.476,160.925,-5.000],[0.00000000,0.24421100,-0.96972212,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.173,160.954,-5.000],[0.00000000,0.24409844,-0.96975046,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.328,160.970,-3.653],[0.00000000,0.24403284,-0.96976697,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.173,161.014,0.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.173,161.014,5.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.173,161.014,6.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.173,161.014,15.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_692()
    MoveL [[86.965,154.810,6.000],[0.00000000,0.24614312,-0.96923349,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.965,154.810,5.000],[0.00000000,0.24614312,-0.96923349,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.965,154.810,0.000],[0.00000000,0.24614312,-0.96923349,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[92.810,154.880,-3.653],[0.00000000,0.24593278,-0.96928689,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.965,154.904,-5.000],[0.00000000,0.24557884,-0.96937662,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[95.985,154.915,-5.000],[0.00000000,0.24541131,-0.96941905,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[99.829,154.952,-5.000],[0.00000000,0.24488104,-0.96955313,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.341,154.992,-5.000],[0.00000000,0.24449922,-0.96964949,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.523,155.035,-5.000],[0.00000000,0.24421100,-0.96972212,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.217,155.063,-5.000],[0.00000000,0.24409847,-0.96975045,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.372,155.080,-3.653],[0.00000000,0.24403284,-0.96976697,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.217,155.123,0.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.217,155.123,5.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.217,155.123,6.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.217,155.123,15.000],[0.00000000,0.24398023,-0.96978021,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_693()
    MoveL [[202.078,212.228,6.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.078,212.228,5.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.078,212.228,0.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[202.045,206.383,-3.653],[0.00000000,0.51381836,-0.85789900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.031,204.229,-5.000],[0.00000000,0.51368859,-0.85797671,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.983,196.827,-5.000],[0.00000000,0.51324277,-0.85824348,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.909,187.829,-5.000],[0.00000000,0.51240005,-0.85874687,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.821,179.389,-5.000],[0.00000000,0.51144076,-0.85931854,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.748,173.663,-5.000],[0.00000000,0.51086252,-0.85966243,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.720,171.508,-3.653],[0.00000000,0.51064487,-0.85979173,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.638,165.664,0.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.638,165.664,5.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.638,165.664,6.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.638,165.664,15.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_694()
    MoveL [[196.188,212.262,6.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.188,212.262,5.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.188,212.262,0.000],[0.00000000,0.51399894,-0.85779082,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.155,206.417,-3.653],[0.00000000,0.51381836,-0.85789900,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.141,204.262,-5.000],[0.00000000,0.51368846,-0.85797679,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.093,196.870,-5.000],[0.00000000,0.51324278,-0.85824347,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.018,187.884,-5.000],[0.00000000,0.51240007,-0.85874686,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.931,179.458,-5.000],[0.00000000,0.51144079,-0.85931852,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.857,173.746,-5.000],[0.00000000,0.51086296,-0.85966217,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.830,171.592,-3.653],[0.00000000,0.51064489,-0.85979172,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.748,165.747,0.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.748,165.747,5.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.748,165.747,6.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.748,165.747,15.000],[0.00000000,0.51036063,-0.85996048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_695()
    MoveL [[207.798,125.780,6.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.798,125.780,5.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.798,125.780,0.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.250,122.108,-3.653],[0.00000000,0.54487159,-0.83851950,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.541,120.796,-5.000],[0.00000000,0.53815726,-0.84284445,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.882,119.523,-5.000],[0.00000000,0.53160901,-0.84698988,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.882,116.689,-5.000],[0.00000000,0.51729351,-0.85580805,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.240,113.598,-5.000],[0.00000000,0.50633465,-0.86233707,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.952,110.244,-5.000],[0.00000000,0.49768486,-0.86735793,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.854,107.745,-5.000],[0.00000000,0.49389142,-0.86952358,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.014,106.624,-3.653],[0.00000000,0.49218505,-0.87049060,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.001,103.619,0.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[175.001,103.619,5.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.001,103.619,6.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.001,103.619,15.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_696()
    MoveL [[204.098,130.363,6.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.098,130.363,5.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.098,130.363,0.000],[0.00000000,0.54998686,-0.83517331,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.550,126.692,-3.653],[0.00000000,0.54484586,-0.83853622,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.840,125.380,-5.000],[0.00000000,0.53767510,-0.84315211,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[196.393,124.269,-5.000],[0.00000000,0.53157274,-0.84701265,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[192.551,121.548,-5.000],[0.00000000,0.51727850,-0.85581713,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.033,118.539,-5.000],[0.00000000,0.50632772,-0.86234114,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.843,115.247,-5.000],[0.00000000,0.49768137,-0.86735994,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.826,112.798,-5.000],[0.00000000,0.49391288,-0.86951140,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.986,111.676,-3.653],[0.00000000,0.49218384,-0.87049128,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.972,108.672,0.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[171.972,108.672,5.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.972,108.672,6.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.972,108.672,15.000],[0.00000000,0.49053456,-0.87142174,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_697()
    MoveL [[153.366,96.513,6.000],[0.00000000,0.03755502,-0.99929456,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.366,96.513,5.000],[0.00000000,0.03755502,-0.99929456,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.366,96.513,0.000],[0.00000000,0.03755502,-0.99929456,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.416,93.406,-3.653],[0.00000000,0.04125288,-0.99914874,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[147.331,92.702,-4.461],[0.00000000,0.05238740,-0.99862684,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[146.622,92.211,-5.000],[0.00000000,0.06237186,-0.99805298,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[146.272,91.969,-5.000],[0.00000000,0.06729999,-0.99773279,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[145.239,91.208,-5.000],[0.00000000,0.08227895,-0.99660934,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[144.232,90.418,-5.000],[0.00000000,0.09729413,-0.99525567,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[143.250,89.598,-5.000],[0.00000000,0.11231488,-0.99367267,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[142.293,88.749,-5.000],[0.00000000,0.12731036,-0.99186293,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[141.362,87.871,-5.000],[0.00000000,0.14224993,-0.98983077,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[140.455,86.963,-5.000],[0.00000000,0.15710349,-0.98758215,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[139.573,86.026,-5.000],[0.00000000,0.17184182,-0.98512455,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[138.716,85.058,-5.000],[0.00000000,0.18643693,-0.98246693,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[137.883,84.060,-5.000],[0.00000000,0.20086230,-0.97961948,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[137.074,83.031,-5.000],[0.00000000,0.21509319,-0.97659353,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[136.290,81.972,-5.000],[0.00000000,0.22910679,-0.97340129,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[135.531,80.882,-5.000],[0.00000000,0.24288240,-0.97005574,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[134.795,79.761,-5.000],[0.00000000,0.25640156,-0.96657035,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[134.084,78.609,-5.000],[0.00000000,0.26964808,-0.96295894,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[133.398,77.425,-5.000],[0.00000000,0.28260810,-0.95923546,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[132.735,76.210,-5.000],[0.00000000,0.29834996,-0.95445655,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[131.484,73.684,-5.000],[0.00000000,0.31956835,-0.94756323,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.332,71.030,-5.000],[0.00000000,0.34268263,-0.93945123,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[130.041,70.261,-5.000],[0.00000000,0.34727088,-0.93776486,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[129.278,68.246,-3.653],[0.00000000,0.35926918,-0.93323398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.335,62.733,0.000],[0.00000000,0.36463382,-0.93115100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.335,62.733,5.000],[0.00000000,0.36463382,-0.93115100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.335,62.733,6.000],[0.00000000,0.36463382,-0.93115100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.335,62.733,15.000],[0.00000000,0.36463382,-0.93115100,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_698()
    MoveL [[150.234,101.502,6.000],[0.00000000,0.49952181,-0.86630131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.234,101.502,5.000],[0.00000000,0.49952181,-0.86630131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.234,101.502,0.000],[0.00000000,0.49952181,-0.86630131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[145.284,98.394,-3.653],[0.00000000,0.50272516,-0.86444630,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[144.052,97.596,-4.571],[0.00000000,0.51233020,-0.85878855,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[143.487,97.205,-5.000],[0.00000000,0.51834089,-0.85517409,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[142.849,96.763,-5.000],[0.00000000,0.52510209,-0.85103925,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[141.673,95.897,-5.000],[0.00000000,0.53782561,-0.84305611,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[140.526,94.997,-5.000],[0.00000000,0.55047374,-0.83485248,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[139.408,94.063,-5.000],[0.00000000,0.56301978,-0.82644342,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[138.318,93.096,-5.000],[0.00000000,0.57543768,-0.81784563,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[137.257,92.096,-5.000],[0.00000000,0.58770235,-0.80907722,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[136.225,91.063,-5.000],[0.00000000,0.59978995,-0.80015749,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[135.222,89.997,-5.000],[0.00000000,0.61167816,-0.79110671,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[134.249,88.898,-5.000],[0.00000000,0.62334639,-0.78194583,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[133.305,87.768,-5.000],[0.00000000,0.63477595,-0.77269625,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[132.391,86.604,-5.000],[0.00000000,0.64595023,-0.76337952,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[131.506,85.409,-5.000],[0.00000000,0.65685478,-0.75401710,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[130.651,84.182,-5.000],[0.00000000,0.66747734,-0.74463011,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[129.825,82.924,-5.000],[0.00000000,0.67780786,-0.73523908,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[129.029,81.634,-5.000],[0.00000000,0.68783848,-0.72586378,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[128.263,80.313,-5.000],[0.00000000,0.69756344,-0.71652303,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[127.526,78.960,-5.000],[0.00000000,0.70925259,-0.70495444,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[126.141,76.164,-5.000],[0.00000000,0.72479912,-0.68896026,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.873,73.245,-5.000],[0.00000000,0.74145781,-0.67099949,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[124.485,72.219,-5.000],[0.00000000,0.74545364,-0.66655747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[123.722,70.204,-3.653],[0.00000000,0.75323131,-0.65775573,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.779,64.691,0.000],[0.00000000,0.75700837,-0.65340518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.779,64.691,5.000],[0.00000000,0.75700837,-0.65340518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.779,64.691,6.000],[0.00000000,0.75700837,-0.65340518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.779,64.691,15.000],[0.00000000,0.75700837,-0.65340518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_699()
    MoveL [[80.537,98.659,6.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.537,98.659,5.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.537,98.659,0.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[75.490,101.607,-3.653],[0.00000000,0.87601569,-0.48228261,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.733,102.597,-4.913],[0.00000000,0.88112628,-0.47288104,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[73.611,102.662,-5.000],[0.00000000,0.88160697,-0.47198426,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[71.823,103.606,-5.000],[0.00000000,0.88850316,-0.45887049,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.544,105.673,-5.000],[0.00000000,0.89694009,-0.44215210,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.660,107.801,-5.000],[0.00000000,0.90465917,-0.42613587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.174,109.986,-5.000],[0.00000000,0.91078421,-0.41288271,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.113,111.480,-5.000],[0.00000000,0.91338840,-0.40708922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.090,112.224,-3.653],[0.00000000,0.91467156,-0.40419790,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.582,114.179,0.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.582,114.179,5.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.582,114.179,6.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.582,114.179,15.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_700()
    MoveL [[83.508,103.745,6.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.508,103.745,5.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.508,103.745,0.000],[0.00000000,0.87417815,-0.48560536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.460,106.693,-3.653],[0.00000000,0.87601106,-0.48229102,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.583,107.752,-5.000],[0.00000000,0.88103910,-0.47304345,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[76.553,107.769,-5.000],[0.00000000,0.88111857,-0.47289541,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[74.508,108.849,-5.000],[0.00000000,0.88849266,-0.45889083,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.997,111.029,-5.000],[0.00000000,0.89692911,-0.44217436,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.922,113.240,-5.000],[0.00000000,0.90465343,-0.42614807,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.277,115.488,-5.000],[0.00000000,0.91078103,-0.41288971,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.082,117.032,-5.000],[0.00000000,0.91341435,-0.40703099,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.060,117.776,-3.653],[0.00000000,0.91467041,-0.40420050,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.551,119.730,0.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.551,119.730,5.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.551,119.730,6.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.551,119.730,15.000],[0.00000000,0.91583902,-0.40154564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_701()
    MoveL [[79.820,128.548,6.000],[0.00000000,0.98742639,0.15807951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.820,128.548,5.000],[0.00000000,0.98742639,0.15807951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.820,128.548,0.000],[0.00000000,0.98742639,0.15807951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[85.583,127.571,-3.653],[0.00000000,0.98749862,0.15762762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.706,127.207,-5.000],[0.00000000,0.98756845,0.15718957,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.627,126.535,-5.000],[0.00000000,0.98769681,0.15638097,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.199,125.386,-5.000],[0.00000000,0.98792864,0.15490964,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.298,124.125,-5.000],[0.00000000,0.98812529,0.15365026,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.804,123.134,-5.000],[0.00000000,0.98821996,0.15304025,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.925,122.752,-3.653],[0.00000000,0.98825632,0.15280526,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.676,121.710,0.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.676,121.710,5.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.676,121.710,6.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.676,121.710,15.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_702()
    MoveL [[80.805,134.356,6.000],[0.00000000,0.98742639,0.15807951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.805,134.356,5.000],[0.00000000,0.98742639,0.15807951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.805,134.356,0.000],[0.00000000,0.98742639,0.15807951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.567,133.379,-3.653],[0.00000000,0.98749861,0.15762769,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.691,133.015,-5.000],[0.00000000,0.98756820,0.15719112,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.632,132.339,-5.000],[0.00000000,0.98769680,0.15638107,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.221,131.187,-5.000],[0.00000000,0.98792863,0.15490970,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.335,129.924,-5.000],[0.00000000,0.98812529,0.15365030,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.854,128.930,-5.000],[0.00000000,0.98822001,0.15303988,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.975,128.548,-3.653],[0.00000000,0.98825632,0.15280528,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.726,127.506,0.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.726,127.506,5.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.726,127.506,6.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.726,127.506,15.000],[0.00000000,0.98829682,0.15254311,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_703()
    MoveL [[98.011,128.270,6.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.011,128.270,5.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.011,128.270,0.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.580,126.494,-3.653],[0.00000000,0.99623379,0.08670776,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.629,125.826,-5.000],[0.00000000,0.99634642,0.08540384,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.326,124.296,-5.000],[0.00000000,0.99659818,0.08241399,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.604,121.836,-5.000],[0.00000000,0.99700742,0.07730590,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.411,119.114,-5.000],[0.00000000,0.99733988,0.07289141,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.718,116.857,-5.000],[0.00000000,0.99750217,0.07063582,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.747,116.131,-3.653],[0.00000000,0.99755329,0.06991019,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.243,114.141,0.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[139.243,114.141,5.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.243,114.141,6.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.243,114.141,15.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_704()
    MoveL [[99.801,133.882,6.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.801,133.882,5.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.801,133.882,0.000],[0.00000000,0.99609787,0.08825550,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[105.370,132.106,-3.653],[0.00000000,0.99623374,0.08670836,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.419,131.439,-5.000],[0.00000000,0.99634526,0.08541735,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.183,129.886,-5.000],[0.00000000,0.99659810,0.08241497,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.517,127.407,-5.000],[0.00000000,0.99700737,0.07730652,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.374,124.668,-5.000],[0.00000000,0.99733985,0.07289181,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.724,122.396,-5.000],[0.00000000,0.99750242,0.07063234,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.753,121.669,-3.653],[0.00000000,0.99755328,0.06991036,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.249,119.679,0.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[141.249,119.679,5.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.249,119.679,6.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.249,119.679,15.000],[0.00000000,0.99761793,0.06898164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_705()
    MoveL [[151.479,115.141,6.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.479,115.141,5.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.479,115.141,0.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.111,112.830,-3.653],[0.00000000,0.99932621,-0.03670309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.141,111.956,-5.000],[0.00000000,0.99947229,-0.03248309,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[142.703,111.318,-5.000],[0.00000000,0.99956763,-0.02940319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[138.841,109.520,-5.000],[0.00000000,0.99977039,-0.02142828,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.518,107.435,-5.000],[0.00000000,0.99988434,-0.01520881,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.733,105.060,-5.000],[0.00000000,0.99994774,-0.01022289,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.404,103.371,-5.000],[0.00000000,0.99996644,-0.00819281,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.482,102.396,-3.653],[0.00000000,0.99997535,-0.00702072,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.280,99.732,0.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.280,99.732,5.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.280,99.732,6.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.280,99.732,15.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_706()
    MoveL [[153.808,109.731,6.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.808,109.731,5.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.808,109.731,0.000],[0.00000000,0.99921970,-0.03949664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.439,107.420,-3.653],[0.00000000,0.99932645,-0.03669659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.470,106.546,-5.000],[0.00000000,0.99947721,-0.03233121,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[145.145,105.957,-5.000],[0.00000000,0.99956791,-0.02939386,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[141.366,104.198,-5.000],[0.00000000,0.99977048,-0.02142411,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.109,102.144,-5.000],[0.00000000,0.99988437,-0.01520676,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.375,99.796,-5.000],[0.00000000,0.99994776,-0.01022180,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.090,98.129,-5.000],[0.00000000,0.99996636,-0.00820176,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.168,97.154,-3.653],[0.00000000,0.99997536,-0.00702033,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.965,94.489,0.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.965,94.489,5.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.965,94.489,6.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[121.965,94.489,15.000],[0.00000000,0.99998168,-0.00605344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_707()
    MoveL [[152.100,55.598,6.000],[0.00000000,0.93531813,0.35380784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.100,55.598,5.000],[0.00000000,0.93531813,0.35380784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.100,55.598,0.000],[0.00000000,0.93531813,0.35380784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.029,50.132,-3.653],[0.00000000,0.93324501,0.35924052,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.313,48.099,-5.000],[0.00000000,0.93225584,0.36179973,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.649,37.701,-5.000],[0.00000000,0.92708551,0.37484992,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.660,24.570,-5.000],[0.00000000,0.91897013,0.39432714,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.606,12.824,-5.000],[0.00000000,0.91390428,0.40592977,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.064,10.738,-3.653],[0.00000000,0.91298944,0.40798319,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.702,5.054,0.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[136.702,5.054,5.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.702,5.054,6.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.702,5.054,15.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_708()
    MoveL [[146.591,57.684,6.000],[0.00000000,0.93531813,0.35380784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.591,57.684,5.000],[0.00000000,0.93531813,0.35380784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.591,57.684,0.000],[0.00000000,0.93531813,0.35380784,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.521,52.218,-3.653],[0.00000000,0.93324582,0.35923842,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.804,50.186,-5.000],[0.00000000,0.93227659,0.36174625,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.051,39.534,-5.000],[0.00000000,0.92708705,0.37484611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.990,26.165,-5.000],[0.00000000,0.91897147,0.39432402,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.878,14.197,-5.000],[0.00000000,0.91389059,0.40596058,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.336,12.112,-3.653],[0.00000000,0.91299007,0.40798179,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.973,6.428,0.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.973,6.428,5.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.973,6.428,6.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.973,6.428,15.000],[0.00000000,0.91103138,0.41233702,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
