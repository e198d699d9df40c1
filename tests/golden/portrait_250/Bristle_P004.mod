MODULE Bristle_P004
  ! bristle painting program Bristle: module 5 of 6: part 4, strokes 436..588; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part004()
    ! stroke 436: source stroke 149, grey50
    IF nLastStroke < 436 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.0826,38.0871,11.7188,0.0000,40.1941,116.5860],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_436;
      nLastStroke := 436;
    ENDIF
    ! stroke 437: source stroke 149, grey50
    IF nLastStroke < 437 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[57.676,94.019,15.000],[0.00000000,0.94923723,-0.31456108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.4157,37.5102,12.6810,0.0000,39.8088,117.2529],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_437;
      nLastStroke := 437;
    ENDIF
    ! stroke 438: source stroke 89, grey50
    IF nLastStroke < 438 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[46.760,117.613,15.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.5637,33.9723,18.5118,0.0000,37.5159,117.4041],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_438;
      nLastStroke := 438;
    ENDIF
    ! stroke 439: source stroke 89, grey50
    IF nLastStroke < 439 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[54.345,116.990,15.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.4519,33.8346,18.7362,0.0000,37.4292,118.5159],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_439;
      nLastStroke := 439;
    ENDIF
    ! stroke 440: source stroke 89, grey50
    IF nLastStroke < 440 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-9.6499,32.9569,20.1615,0.0000,36.8816,191.4756],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_440;
      nLastStroke := 440;
    ENDIF
    ! stroke 441: source stroke 151, grey50
    IF nLastStroke < 441 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[30.572,200.919,15.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.5224,21.5957,37.7336,0.0000,30.6707,181.3721],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_441;
      nLastStroke := 441;
    ENDIF
    ! stroke 442: source stroke 151, grey50
    IF nLastStroke < 442 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[36.391,201.832,15.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.5508,21.1792,38.3418,0.0000,30.4789,182.3436],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_442;
      nLastStroke := 442;
    ENDIF
    ! stroke 443: source stroke 120, grey50
    IF nLastStroke < 443 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,166.022,15.000],[0.00000000,0.64692417,-0.76255434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-20.5046,28.4921,27.2742,0.0000,34.2337,168.8752],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_443;
      nLastStroke := 443;
    ENDIF
    ! stroke 444: source stroke 120, grey50
    IF nLastStroke < 444 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,190.425,15.000],[0.00000000,0.55727702,-0.83032663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.9719,24.8416,32.8982,0.0000,32.2602,180.2927],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_444;
      nLastStroke := 444;
    ENDIF
    ! stroke 445: source stroke 120, grey50
    IF nLastStroke < 445 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-21.8474,23.0350,35.6099,0.0000,31.3551,108.7701],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_445;
      nLastStroke := 445;
    ENDIF
    ! stroke 446: source stroke 129, grey50
    IF nLastStroke < 446 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[13.010,135.009,15.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.0575,32.5748,20.7794,0.0000,36.6458,109.7098],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_446;
      nLastStroke := 446;
    ENDIF
    ! stroke 447: source stroke 129, grey50
    IF nLastStroke < 447 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[9.904,131.890,15.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.3627,33.2125,19.7473,0.0000,37.0402,109.4046],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_447;
      nLastStroke := 447;
    ENDIF
    ! stroke 448: source stroke 129, grey50
    IF nLastStroke < 448 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[9.476,127.509,15.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.2307,33.9204,18.5965,0.0000,37.4832,109.5366],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_448;
      nLastStroke := 448;
    ENDIF
    ! stroke 449: source stroke 103, grey50
    IF nLastStroke < 449 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[67.419,106.428,15.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.3235,35.2045,16.4953,0.0000,38.3002,140.7078],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_449;
      nLastStroke := 449;
    ENDIF
    ! stroke 450: source stroke 103, grey50
    IF nLastStroke < 450 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-8.7491,35.7454,15.6052,0.0000,38.6494,140.2822],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_450;
      nLastStroke := 450;
    ENDIF
    ! stroke 451: source stroke 103, grey50
    IF nLastStroke < 451 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[59.601,103.669,15.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.3700,35.8582,15.4191,0.0000,38.7227,139.6613],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_451;
      nLastStroke := 451;
    ENDIF
    ! stroke 452: source stroke 105, grey50
    IF nLastStroke < 452 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[43.409,131.729,15.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.4922,31.8275,21.9830,0.0000,36.1895,118.7233],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_452;
      nLastStroke := 452;
    ENDIF
    ! stroke 453: source stroke 105, grey50
    IF nLastStroke < 453 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[50.964,130.809,15.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.3394,31.7202,22.1554,0.0000,36.1245,119.8762],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_453;
      nLastStroke := 453;
    ENDIF
    ! stroke 454: source stroke 105, grey50
    IF nLastStroke < 454 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[57.394,134.882,15.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.4902,30.8733,23.5105,0.0000,35.6162,120.7254],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_454;
      nLastStroke := 454;
    ENDIF
    ! stroke 455: source stroke 108, grey50
    IF nLastStroke < 455 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.7480,27.6979,28.5133,0.0000,33.7888,211.8135],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_455;
      nLastStroke := 455;
    ENDIF
    ! stroke 456: source stroke 108, grey50
    IF nLastStroke < 456 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[48.493,152.774,15.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.4259,28.3290,27.5293,0.0000,34.1417,212.1356],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_456;
      nLastStroke := 456;
    ENDIF
    ! stroke 457: source stroke 108, grey50
    IF nLastStroke < 457 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[52.033,150.159,15.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.7814,28.6209,27.0725,0.0000,34.3067,212.7802],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_457;
      nLastStroke := 457;
    ENDIF
    ! stroke 458: source stroke 99, grey70
    IF nLastStroke < 458 THEN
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
      MoveAbsJ [[6.4443,22.9747,35.6996,0.0000,31.3257,184.1734],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_458;
      nLastStroke := 458;
    ENDIF
    ! stroke 459: source stroke 99, grey70
    IF nLastStroke < 459 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[153.952,177.401,15.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[5.1284,23.2482,35.2925,0.0000,31.4593,182.8575],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_459;
      nLastStroke := 459;
    ENDIF
    ! stroke 460: source stroke 99, grey70
    IF nLastStroke < 460 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[149.919,170.947,15.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[4.3307,24.2279,33.8250,0.0000,31.9471,182.0598],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_460;
      nLastStroke := 460;
    ENDIF
    ! stroke 461: source stroke 98, grey70
    IF nLastStroke < 461 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[11.6819,30.3243,24.3845,0.0000,35.2912,225.0574],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_461;
      nLastStroke := 461;
    ENDIF
    ! stroke 462: source stroke 98, grey70
    IF nLastStroke < 462 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[192.459,136.794,15.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.5218,30.5645,24.0026,0.0000,35.4329,223.8972],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_462;
      nLastStroke := 462;
    ENDIF
    ! stroke 463: source stroke 98, grey70
    IF nLastStroke < 463 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[185.178,139.013,15.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[9.4644,30.0070,24.8879,0.0000,35.1051,222.8398],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_463;
      nLastStroke := 463;
    ENDIF
    ! stroke 464: source stroke 96, grey70
    IF nLastStroke < 464 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[5.5046,21.6959,37.5869,0.0000,30.7172,126.5772],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_464;
      nLastStroke := 464;
    ENDIF
    ! stroke 465: source stroke 96, grey70
    IF nLastStroke < 465 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[162.745,187.620,15.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.8896,21.7601,37.4928,0.0000,30.7471,127.9622],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_465;
      nLastStroke := 465;
    ENDIF
    ! stroke 466: source stroke 96, grey70
    IF nLastStroke < 466 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[168.357,192.762,15.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.0324,21.0543,38.5238,0.0000,30.4220,129.1050],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_466;
      nLastStroke := 466;
    ENDIF
    ! stroke 467: source stroke 115, grey70
    IF nLastStroke < 467 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[127.579,234.436,15.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.5565,13.6686,48.7741,0.0000,27.5573,122.3041],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_467;
      nLastStroke := 467;
    ENDIF
    ! stroke 468: source stroke 115, grey70
    IF nLastStroke < 468 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[0.6582,12.6643,50.0855,0.0000,27.2502,66.7735],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_468;
      nLastStroke := 468;
    ENDIF
    ! stroke 469: source stroke 101, grey70
    IF nLastStroke < 469 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[103.966,238.812,15.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.6041,13.0639,49.5662,0.0000,27.3699,83.2562],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_469;
      nLastStroke := 469;
    ENDIF
    ! stroke 470: source stroke 101, grey70
    IF nLastStroke < 470 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[101.542,246.027,15.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-5.2770,11.8611,51.1190,0.0000,27.0199,82.5833],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_470;
      nLastStroke := 470;
    ENDIF
    ! stroke 471: source stroke 101, grey70
    IF nLastStroke < 471 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[95.001,249.900,15.000],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.8399,11.3108,51.8190,0.0000,26.8702,81.5454],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_471;
      nLastStroke := 471;
    ENDIF
    ! stroke 472: source stroke 114, grey70
    IF nLastStroke < 472 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-11.9060,21.0171,38.5778,0.0000,30.4051,-4.7360],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_472;
      nLastStroke := 472;
    ENDIF
    ! stroke 473: source stroke 114, grey70
    IF nLastStroke < 473 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[68.546,197.842,15.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.5828,20.5855,39.2039,0.0000,30.2106,-3.4129],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_473;
      nLastStroke := 473;
    ENDIF
    ! stroke 474: source stroke 114, grey70
    IF nLastStroke < 474 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[73.584,203.548,15.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.8393,19.5285,40.7235,0.0000,29.7480,-2.6694],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_474;
      nLastStroke := 474;
    ENDIF
    ! stroke 475: source stroke 182, grey70
    IF nLastStroke < 475 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[50.901,249.900,15.000],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.5034,12.8604,49.8311,0.0000,27.3085,-30.6884],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_475;
      nLastStroke := 475;
    ENDIF
    ! stroke 476: source stroke 182, grey70
    IF nLastStroke < 476 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[44.848,247.992,15.000],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.6435,13.4762,49.0270,0.0000,27.4968,-30.7015],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_476;
      nLastStroke := 476;
    ENDIF
    ! stroke 477: source stroke 158, grey70
    IF nLastStroke < 477 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-11.7267,20.9087,38.7353,0.0000,30.3560,70.8369],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_477;
      nLastStroke := 477;
    ENDIF
    ! stroke 478: source stroke 158, grey70
    IF nLastStroke < 478 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[64.172,202.596,15.000],[0.00000000,0.91284911,-0.40829707,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.5594,19.9648,40.0986,0.0000,29.9366,126.6364],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_478;
      nLastStroke := 478;
    ENDIF
    ! stroke 479: source stroke 148, grey70
    IF nLastStroke < 479 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[82.740,178.161,15.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.4805,23.3618,35.1232,0.0000,31.5151,180.9904],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_479;
      nLastStroke := 479;
    ENDIF
    ! stroke 480: source stroke 148, grey70
    IF nLastStroke < 480 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[77.182,176.209,15.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.4008,23.7955,34.4744,0.0000,31.7300,180.0702],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_480;
      nLastStroke := 480;
    ENDIF
    ! stroke 481: source stroke 169, grey70
    IF nLastStroke < 481 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[56.529,225.154,15.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-13.9892,16.6339,44.7825,0.0000,28.5836,204.1843],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_481;
      nLastStroke := 481;
    ENDIF
    ! stroke 482: source stroke 169, grey70
    IF nLastStroke < 482 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[62.323,224.095,15.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.7986,16.5822,44.8536,0.0000,28.5642,205.3749],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_482;
      nLastStroke := 482;
    ENDIF
    ! stroke 483: source stroke 135, grey10
    IF nLastStroke < 483 THEN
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
      MoveAbsJ [[-21.4576,26.0619,31.0390,0.0000,32.8991,272.4508],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_483;
      nLastStroke := 483;
    ENDIF
    ! stroke 484: source stroke 135, grey10
    IF nLastStroke < 484 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,193.525,15.000],[0.00000000,0.17911983,0.98382726,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-22.1727,24.3808,33.5947,0.0000,32.0246,268.4643],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_484;
      nLastStroke := 484;
    ENDIF
    ! stroke 485: source stroke 135, grey10
    IF nLastStroke < 485 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[1.114,204.788,15.000],[0.00000000,0.17597982,0.98439377,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-22.7655,22.6463,36.1867,0.0000,31.1670,267.5059],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_485;
      nLastStroke := 485;
    ENDIF
    ! stroke 486: source stroke 145, grey10
    IF nLastStroke < 486 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[71.574,164.382,15.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.0449,25.8074,31.4286,0.0000,32.7641,118.6779],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_486;
      nLastStroke := 486;
    ENDIF
    ! stroke 487: source stroke 145, grey10
    IF nLastStroke < 487 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[70.560,158.579,15.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.0596,26.7520,29.9781,0.0000,33.2699,118.6632],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_487;
      nLastStroke := 487;
    ENDIF
    ! stroke 488: source stroke 142, grey10
    IF nLastStroke < 488 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[10.7229,38.3967,11.2012,0.0000,40.4021,180.4431],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_488;
      nLastStroke := 488;
    ENDIF
    ! stroke 489: source stroke 142, grey10
    IF nLastStroke < 489 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[205.634,97.486,15.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.3279,37.3387,12.9664,0.0000,39.6948,181.0481],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_489;
      nLastStroke := 489;
    ENDIF
    ! stroke 490: source stroke 142, grey10
    IF nLastStroke < 490 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[212.433,100.907,15.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.3572,37.0093,13.5140,0.0000,39.4767,182.0773],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_490;
      nLastStroke := 490;
    ENDIF
    ! stroke 491: source stroke 157, grey50
    IF nLastStroke < 491 THEN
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
      MoveAbsJ [[12.9709,42.5398,4.1952,0.0000,43.2649,125.9213],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_491;
      nLastStroke := 491;
    ENDIF
    ! stroke 492: source stroke 157, grey50
    IF nLastStroke < 492 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[223.374,76.606,15.000],[0.00000000,0.98001091,-0.19894377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.0804,41.5046,5.9590,0.0000,42.5365,126.0308],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_492;
      nLastStroke := 492;
    ENDIF
    ! stroke 493: source stroke 109, grey50
    IF nLastStroke < 493 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[210.298,115.959,15.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.5225,34.4820,17.6796,0.0000,37.8384,83.7188],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_493;
      nLastStroke := 493;
    ENDIF
    ! stroke 494: source stroke 109, grey50
    IF nLastStroke < 494 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[214.689,109.742,15.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.9430,35.6484,15.7650,0.0000,38.5866,84.1393],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_494;
      nLastStroke := 494;
    ENDIF
    ! stroke 495: source stroke 109, grey50
    IF nLastStroke < 495 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[13.8922,36.2623,14.7517,0.0000,38.9859,12.9308],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_495;
      nLastStroke := 495;
    ENDIF
    ! stroke 496: source stroke 111, grey50
    IF nLastStroke < 496 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,143.153,15.000],[0.00000000,0.76618407,0.64262117,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[19.2905,31.9696,21.7547,0.0000,36.2758,29.3154],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_496;
      nLastStroke := 496;
    ENDIF
    ! stroke 497: source stroke 111, grey50
    IF nLastStroke < 497 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,153.843,15.000],[0.00000000,0.73482904,0.67825237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[19.8404,30.3354,24.3669,0.0000,35.2977,24.4260],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_497;
      nLastStroke := 497;
    ENDIF
    ! stroke 498: source stroke 111, grey50
    IF nLastStroke < 498 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[246.076,160.236,15.000],[0.00000000,0.99396745,0.10967546,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[19.6137,29.1558,26.2322,0.0000,34.6119,97.0205],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_498;
      nLastStroke := 498;
    ENDIF
    ! stroke 499: source stroke 190, grey50
    IF nLastStroke < 499 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[204.503,109.818,15.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.5169,35.2770,16.3762,0.0000,38.3469,62.0231],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_499;
      nLastStroke := 499;
    ENDIF
    ! stroke 500: source stroke 190, grey50
    IF nLastStroke < 500 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[209.938,107.546,15.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.2120,35.8331,15.4605,0.0000,38.7064,62.7182],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_500;
      nLastStroke := 500;
    ENDIF
    ! stroke 501: source stroke 104, grey50
    IF nLastStroke < 501 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[11.2799,23.6644,34.6709,0.0000,31.6647,23.3095],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_501;
      nLastStroke := 501;
    ENDIF
    ! stroke 502: source stroke 104, grey50
    IF nLastStroke < 502 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[192.994,178.305,15.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.9344,24.0363,34.1132,0.0000,31.8506,23.9640],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_502;
      nLastStroke := 502;
    ENDIF
    ! stroke 503: source stroke 104, grey50
    IF nLastStroke < 503 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[197.151,179.749,15.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.6966,23.9521,34.2395,0.0000,31.8083,24.7262],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_503;
      nLastStroke := 503;
    ENDIF
    ! stroke 504: source stroke 245, grey50
    IF nLastStroke < 504 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[105.283,200.615,15.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.7679,19.3911,40.9197,0.0000,29.6892,64.3638],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_504;
      nLastStroke := 504;
    ENDIF
    ! stroke 505: source stroke 245, grey50
    IF nLastStroke < 505 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[105.894,206.474,15.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.7242,18.4296,42.2825,0.0000,29.2878,64.4074],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_505;
      nLastStroke := 505;
    ENDIF
    ! stroke 506: source stroke 175, grey50
    IF nLastStroke < 506 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-20.0116,26.9183,29.7215,0.0000,33.3602,128.4492],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_506;
      nLastStroke := 506;
    ENDIF
    ! stroke 507: source stroke 175, grey50
    IF nLastStroke < 507 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[12.210,174.549,15.000],[0.00000000,0.87266299,-0.48832296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.1146,26.5447,30.2975,0.0000,33.1578,129.3462],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_507;
      nLastStroke := 507;
    ENDIF
    ! stroke 508: source stroke 137, grey50
    IF nLastStroke < 508 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[46.851,132.221,15.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.9963,31.6306,22.2992,0.0000,36.0703,116.4841],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_508;
      nLastStroke := 508;
    ENDIF
    ! stroke 509: source stroke 137, grey50
    IF nLastStroke < 509 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[49.708,139.276,15.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.7897,30.4158,24.2391,0.0000,35.3451,116.6907],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_509;
      nLastStroke := 509;
    ENDIF
    ! stroke 510: source stroke 137, grey50
    IF nLastStroke < 510 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[47.452,146.545,15.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.3747,29.3444,25.9353,0.0000,34.7204,116.1057],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_510;
      nLastStroke := 510;
    ENDIF
    ! stroke 511: source stroke 236, grey70
    IF nLastStroke < 511 THEN
      IF bResume THEN
        ResumeAt [[-49.9936,45.8709,10.3236,0.0000,33.8055,-31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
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
      MoveAbsJ [[-19.5942,31.0541,23.2220,0.0000,35.7240,121.1198],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_511;
      nLastStroke := 511;
    ENDIF
    ! stroke 512: source stroke 236, grey70
    IF nLastStroke < 512 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[0.100,142.798,15.000],[0.00000000,0.90416178,-0.42719020,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.2728,32.0241,21.6670,0.0000,36.3089,121.3059],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_512;
      nLastStroke := 512;
    ENDIF
    ! stroke 513: source stroke 234, grey70
    IF nLastStroke < 513 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[3.508,95.607,15.000],[0.00000000,0.87692678,-0.48062400,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.7219,39.3399,9.6189,0.0000,41.0412,130.7304],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_513;
      nLastStroke := 513;
    ENDIF
    ! stroke 514: source stroke 234, grey70
    IF nLastStroke < 514 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[9.378,96.093,15.000],[0.00000000,0.55132145,-0.83429291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.9742,38.9758,10.2306,0.0000,40.7936,187.1103],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_514;
      nLastStroke := 514;
    ENDIF
    ! stroke 515: source stroke 154, grey70
    IF nLastStroke < 515 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[47.633,154.722,15.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.6297,28.0534,27.9597,0.0000,33.9869,181.9719],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_515;
      nLastStroke := 515;
    ENDIF
    ! stroke 516: source stroke 154, grey70
    IF nLastStroke < 516 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[51.982,150.748,15.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.8088,28.5298,27.2151,0.0000,34.2551,182.7929],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_516;
      nLastStroke := 516;
    ENDIF
    ! stroke 517: source stroke 174, grey70
    IF nLastStroke < 517 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[86.851,191.638,15.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.0525,21.1239,38.4224,0.0000,30.4537,179.7270],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_517;
      nLastStroke := 517;
    ENDIF
    ! stroke 518: source stroke 174, grey70
    IF nLastStroke < 518 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[81.353,189.523,15.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.0023,21.5789,37.7582,0.0000,30.6629,178.7772],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_518;
      nLastStroke := 518;
    ENDIF
    ! stroke 519: source stroke 107, grey70
    IF nLastStroke < 519 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[2.4932,23.7711,34.5110,0.0000,31.7178,127.2668],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_519;
      nLastStroke := 519;
    ENDIF
    ! stroke 520: source stroke 107, grey70
    IF nLastStroke < 520 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[136.510,180.267,15.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.0616,22.6121,36.2374,0.0000,31.1505,126.8351],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_520;
      nLastStroke := 520;
    ENDIF
    ! stroke 521: source stroke 107, grey70
    IF nLastStroke < 521 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[138.905,187.492,15.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.5477,21.4639,37.9264,0.0000,30.6097,127.3212],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_521;
      nLastStroke := 521;
    ENDIF
    ! stroke 522: source stroke 106, grey70
    IF nLastStroke < 522 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[197.918,121.785,15.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.9125,33.1301,19.8810,0.0000,36.9890,177.6814],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[10.2699,33.2646,19.6627,0.0000,37.0726,177.0388],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_523;
      nLastStroke := 523;
    ENDIF
    ! stroke 524: source stroke 106, grey70
    IF nLastStroke < 524 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[189.631,121.539,15.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[9.6912,32.9269,20.2101,0.0000,36.8630,176.4600],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[137.761,233.217,15.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.7385,13.9254,48.4355,0.0000,27.6392,72.2451],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_531;
      nLastStroke := 531;
    ENDIF
    ! stroke 532: source stroke 97, grey70
    IF nLastStroke < 532 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[142.152,239.434,15.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.7661,12.9091,49.7678,0.0000,27.3231,73.2727],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_532;
      nLastStroke := 532;
    ENDIF
    ! stroke 533: source stroke 97, grey70
    IF nLastStroke < 533 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[141.613,247.026,15.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.7572,11.5943,51.4592,0.0000,26.9465,73.2638],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-5.2047,12.9413,49.7259,0.0000,27.3328,85.1283],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_534;
      nLastStroke := 534;
    ENDIF
    ! stroke 535: source stroke 173, grey70
    IF nLastStroke < 535 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[98.576,244.985,15.000],[0.00000000,0.99999578,-0.00290578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-5.9157,12.0909,50.8247,0.0000,27.0844,84.4173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-21.9393,14.3552,47.8655,0.0000,27.7792,-19.1598],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_536;
      nLastStroke := 536;
    ENDIF
    ! stroke 537: source stroke 206, grey30
    IF nLastStroke < 537 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[17.509,249.900,15.000],[0.00000000,0.73262059,0.68063725,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-23.2576,14.7928,47.2815,0.0000,27.9257,-19.0445],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_537;
      nLastStroke := 537;
    ENDIF
    ! stroke 538: source stroke 195, grey30
    IF nLastStroke < 538 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[86.228,189.915,15.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.1271,21.4126,38.0013,0.0000,30.5860,12.9164],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_538;
      nLastStroke := 538;
    ENDIF
    ! stroke 539: source stroke 195, grey30
    IF nLastStroke < 539 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[80.391,189.118,15.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.1657,21.6655,37.6314,0.0000,30.7031,11.8778],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_539;
      nLastStroke := 539;
    ENDIF
    ! stroke 540: source stroke 192, grey30
    IF nLastStroke < 540 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[94.171,143.463,15.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.9420,28.7010,26.9468,0.0000,34.3522,13.0432],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_540;
      nLastStroke := 540;
    ENDIF
    ! stroke 541: source stroke 192, grey30
    IF nLastStroke < 541 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[99.975,144.469,15.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.0263,28.4667,27.3139,0.0000,34.2194,13.9589],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_541;
      nLastStroke := 541;
    ENDIF
    ! stroke 542: source stroke 131, grey30
    IF nLastStroke < 542 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[10.8071,28.4041,27.4118,0.0000,34.1840,47.8864],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_542;
      nLastStroke := 542;
    ENDIF
    ! stroke 543: source stroke 131, grey30
    IF nLastStroke < 543 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[198.877,147.608,15.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.8403,29.0528,26.3944,0.0000,34.5528,48.9197],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_543;
      nLastStroke := 543;
    ENDIF
    ! stroke 544: source stroke 131, grey30
    IF nLastStroke < 544 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[206.089,150.042,15.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.0459,28.9203,26.6027,0.0000,34.4771,50.1252],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_544;
      nLastStroke := 544;
    ENDIF
    ! stroke 545: source stroke 177, grey30
    IF nLastStroke < 545 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[17.2212,16.3149,45.2202,0.0000,28.4649,-23.7675],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_545;
      nLastStroke := 545;
    ENDIF
    ! stroke 546: source stroke 177, grey30
    IF nLastStroke < 546 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[214.025,232.630,15.000],[0.00000000,0.41478359,0.90992009,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.4159,16.3942,45.1116,0.0000,28.4942,-22.5727],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_546;
      nLastStroke := 546;
    ENDIF
    ! stroke 547: source stroke 130, grey30
    IF nLastStroke < 547 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[189.157,233.463,15.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.5340,15.1169,46.8464,0.0000,28.0367,-27.9968],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_547;
      nLastStroke := 547;
    ENDIF
    ! stroke 548: source stroke 130, grey30
    IF nLastStroke < 548 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[196.050,236.692,15.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.1008,14.8777,47.1678,0.0000,27.9545,-26.4300],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_548;
      nLastStroke := 548;
    ENDIF
    ! stroke 549: source stroke 130, grey30
    IF nLastStroke < 549 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[203.429,234.825,15.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.4762,15.5157,46.3083,0.0000,28.1761,-25.0545],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_549;
      nLastStroke := 549;
    ENDIF
    ! stroke 550: source stroke 121, grey30
    IF nLastStroke < 550 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[204.510,210.296,15.000],[0.00000000,0.53034813,0.84777996,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.3470,19.4535,40.8306,0.0000,29.7159,-10.5950],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_550;
      nLastStroke := 550;
    ENDIF
    ! stroke 551: source stroke 121, grey30
    IF nLastStroke < 551 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[14.2678,19.1779,41.2233,0.0000,29.5988,43.9580],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_551;
      nLastStroke := 551;
    ENDIF
    ! stroke 552: source stroke 196, grey30
    IF nLastStroke < 552 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[249.900,115.799,15.000],[0.00000000,0.96231935,0.27192180,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.0088,36.2431,14.7836,0.0000,38.9733,76.4515],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_552;
      nLastStroke := 552;
    ENDIF
    ! stroke 553: source stroke 196, grey30
    IF nLastStroke < 553 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[249.900,121.700,15.000],[0.00000000,0.95170668,0.30700878,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[18.2712,35.3079,16.3253,0.0000,38.3668,72.5131],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_553;
      nLastStroke := 553;
    ENDIF
    ! stroke 554: source stroke 159, grey30
    IF nLastStroke < 554 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.229,0.100,15.000],[0.00000000,0.97068268,0.24036458,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.8285,54.1930,-16.1531,0.0000,51.9600,63.0124],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_554;
      nLastStroke := 554;
    ENDIF
    ! stroke 555: source stroke 159, grey30
    IF nLastStroke < 555 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[138.121,0.100,15.000],[0.00000000,0.52632004,0.85028655,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.5035,54.2195,-16.2001,0.0000,51.9806,-24.9822],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_555;
      nLastStroke := 555;
    ENDIF
    ! stroke 556: source stroke 161, grey10
    IF nLastStroke < 556 THEN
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
      MoveAbsJ [[1.6651,48.0504,-5.3230,0.0000,47.2727,12.2461],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_556;
      nLastStroke := 556;
    ENDIF
    ! stroke 557: source stroke 161, grey10
    IF nLastStroke < 557 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[143.278,26.390,15.000],[0.00000000,0.76929360,0.63889542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.2101,48.7960,-6.6263,0.0000,47.8303,12.7911],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_557;
      nLastStroke := 557;
    ENDIF
    ! stroke 558: source stroke 176, grey10
    IF nLastStroke < 558 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[171.075,57.882,15.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[5.9495,43.2596,2.9642,0.0000,43.7762,-47.3736],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_558;
      nLastStroke := 558;
    ENDIF
    ! stroke 559: source stroke 176, grey10
    IF nLastStroke < 559 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[176.391,60.419,15.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.6682,42.9109,3.5610,0.0000,43.5280,-46.6549],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_559;
      nLastStroke := 559;
    ENDIF
    ! stroke 560: source stroke 156, grey10
    IF nLastStroke < 560 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[183.599,6.855,15.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.7766,53.4637,-14.8567,0.0000,51.3930,-14.1267],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_560;
      nLastStroke := 560;
    ENDIF
    ! stroke 561: source stroke 156, grey10
    IF nLastStroke < 561 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[187.486,11.282,15.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[7.2861,52.6230,-13.3657,0.0000,50.7427,-13.6171],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_561;
      nLastStroke := 561;
    ENDIF
    ! stroke 562: source stroke 178, grey10
    IF nLastStroke < 562 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.7394,45.5450,-0.9698,0.0000,45.4248,-25.1770],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_562;
      nLastStroke := 562;
    ENDIF
    ! stroke 563: source stroke 178, grey10
    IF nLastStroke < 563 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[151.572,39.069,15.000],[0.00000000,0.50816679,0.86125868,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.2994,46.4307,-2.5040,0.0000,46.0733,-25.6170],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_563;
      nLastStroke := 563;
    ENDIF
    ! stroke 564: source stroke 153, grey10
    IF nLastStroke < 564 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[249.900,16.210,15.000],[0.00000000,0.47959850,0.87748805,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.4760,54.1270,-16.0356,0.0000,51.9086,-18.2057],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_564;
      nLastStroke := 564;
    ENDIF
    ! stroke 565: source stroke 153, grey10
    IF nLastStroke < 565 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[244.140,15.611,15.000],[0.00000000,0.47210144,0.88154423,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.8181,53.9456,-15.7130,0.0000,51.7674,-19.8403],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_565;
      nLastStroke := 565;
    ENDIF
    ! stroke 566: source stroke 194, grey10
    IF nLastStroke < 566 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[245.500,57.706,15.000],[0.00000000,0.60122970,0.79907625,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.2400,45.8134,-1.4341,0.0000,45.6207,-0.8440],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_566;
      nLastStroke := 566;
    ENDIF
    ! stroke 567: source stroke 194, grey10
    IF nLastStroke < 567 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[14.5979,46.3500,-2.3640,0.0000,46.0140,-1.4860],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_567;
      nLastStroke := 567;
    ENDIF
    ! stroke 568: source stroke 171, grey10
    IF nLastStroke < 568 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[193.944,89.566,15.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[9.5354,38.3011,11.3610,0.0000,40.3378,-15.1956],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_568;
      nLastStroke := 568;
    ENDIF
    ! stroke 569: source stroke 171, grey10
    IF nLastStroke < 569 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[197.526,94.243,15.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[10.1342,37.6224,12.4942,0.0000,39.8835,-14.5969],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_569;
      nLastStroke := 569;
    ENDIF
    ! stroke 570: source stroke 202, grey10
    IF nLastStroke < 570 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[236.672,114.797,15.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.1671,35.7537,15.5914,0.0000,38.6549,-53.3208],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_570;
      nLastStroke := 570;
    ENDIF
    ! stroke 571: source stroke 202, grey10
    IF nLastStroke < 571 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[235.923,120.640,15.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.2987,34.7871,17.1801,0.0000,38.0328,-53.1892],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_571;
      nLastStroke := 571;
    ENDIF
    ! stroke 572: source stroke 160, grey50
    IF nLastStroke < 572 THEN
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
      MoveAbsJ [[10.6734,25.8397,31.3792,0.0000,32.7812,-24.4350],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_572;
      nLastStroke := 572;
    ENDIF
    ! stroke 573: source stroke 160, grey50
    IF nLastStroke < 573 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[190.661,171.083,15.000],[0.00000000,0.46090970,0.88744704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.2895,25.0959,32.5126,0.0000,32.3915,-23.8189],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_573;
      nLastStroke := 573;
    ENDIF
    ! stroke 574: source stroke 167, grey50
    IF nLastStroke < 574 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[225.905,163.548,15.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.6945,27.6385,28.6056,0.0000,33.7558,-40.4733],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_574;
      nLastStroke := 574;
    ENDIF
    ! stroke 575: source stroke 167, grey50
    IF nLastStroke < 575 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[225.390,157.680,15.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.3445,28.5191,27.2318,0.0000,34.2490,-40.8233],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_575;
      nLastStroke := 575;
    ENDIF
    ! stroke 576: source stroke 125, grey50
    IF nLastStroke < 576 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[157.737,189.883,15.000],[0.00000000,0.16234053,0.98673479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.0260,21.3061,38.1569,0.0000,30.5370,-65.2885],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_576;
      nLastStroke := 576;
    ENDIF
    ! stroke 577: source stroke 125, grey50
    IF nLastStroke < 577 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[6.8949,20.7322,38.9914,0.0000,30.2764,-64.4196],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_577;
      nLastStroke := 577;
    ENDIF
    ! stroke 578: source stroke 139, grey50
    IF nLastStroke < 578 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[142.821,172.817,15.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.1177,23.8543,34.3863,0.0000,31.7594,-46.7668],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_578;
      nLastStroke := 578;
    ENDIF
    ! stroke 579: source stroke 139, grey50
    IF nLastStroke < 579 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[135.249,173.591,15.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.7985,23.6778,34.6508,0.0000,31.6714,-48.0860],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_579;
      nLastStroke := 579;
    ENDIF
    ! stroke 580: source stroke 139, grey50
    IF nLastStroke < 580 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.6756,24.3293,33.6723,0.0000,31.9985,-49.2089],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.8335,41.6643,5.6873,0.0000,42.6483,-22.3306],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_584;
      nLastStroke := 584;
    ENDIF
    ! stroke 585: source stroke 166, grey50
    IF nLastStroke < 585 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[133.058,65.021,15.000],[0.00000000,0.54343734,0.83944974,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.0613,41.5718,5.8446,0.0000,42.5835,-23.1028],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[108.553,82.044,15.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.2535,38.6589,10.7620,0.0000,40.5790,-73.3922],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_588;
      nLastStroke := 588;
    ENDIF
  ENDPROC
  PROC Stroke_436()
    MoveL [[52.360,91.481,6.000],[0.00000000,0.94923723,-0.31456108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.360,91.481,5.000],[0.00000000,0.94923723,-0.31456108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.360,91.481,0.000],[0.00000000,0.94923723,-0.31456108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.842,96.756,-3.653],[0.00000000,0.94846241,-0.31688967,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.933,98.710,-5.000],[0.00000000,0.94782784,-0.31878268,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.265,104.444,-5.000],[0.00000000,0.94594362,-0.32433111,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.064,111.731,-5.000],[0.00000000,0.94212541,-0.33526067,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.239,118.618,-5.000],[0.00000000,0.93758560,-0.34775456,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.791,125.108,-5.000],[0.00000000,0.93212012,-0.36214925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.413,129.164,-5.000],[0.00000000,0.92896848,-0.37015883,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.719,131.204,-3.653],[0.00000000,0.92735694,-0.37417790,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,0.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,5.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,6.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,15.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_437()
    MoveL [[57.676,94.019,6.000],[0.00000000,0.94923723,-0.31456108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.676,94.019,5.000],[0.00000000,0.94923723,-0.31456108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.676,94.019,0.000],[0.00000000,0.94923723,-0.31456108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.158,99.294,-3.653],[0.00000000,0.94846277,-0.31688860,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.249,101.248,-5.000],[0.00000000,0.94781924,-0.31880822,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.631,106.873,-5.000],[0.00000000,0.94594452,-0.32432847,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.485,114.036,-5.000],[0.00000000,0.94212680,-0.33525677,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.719,120.778,-5.000],[0.00000000,0.93758780,-0.34774865,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.335,127.100,-5.000],[0.00000000,0.93212368,-0.36214009,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.024,130.955,-5.000],[0.00000000,0.92902553,-0.37001563,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.331,132.996,-3.653],[0.00000000,0.92735919,-0.37417233,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,0.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,5.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,6.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,15.000],[0.00000000,0.92560401,-0.37849336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_438()
    MoveL [[46.760,117.613,6.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.760,117.613,5.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.760,117.613,0.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.695,125.342,-5.000],[0.00000000,0.94359086,-0.33111372,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.499,126.075,-5.000],[0.00000000,0.94367172,-0.33088320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[39.387,144.387,-5.000],[0.00000000,0.94646767,-0.32279863,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.919,162.370,-5.000],[0.00000000,0.95014750,-0.31180080,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.095,180.023,-5.000],[0.00000000,0.95286668,-0.30338934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.848,180.741,-5.000],[0.00000000,0.95294494,-0.30314344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,0.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,5.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,6.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,15.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_439()
    MoveL [[54.345,116.990,6.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.345,116.990,5.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.345,116.990,0.000],[0.00000000,0.94273512,-0.33354235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.281,124.719,-5.000],[0.00000000,0.94339793,-0.33166299,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.425,127.925,-5.000],[0.00000000,0.94367176,-0.33088307,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.269,146.393,-5.000],[0.00000000,0.94646776,-0.32279836,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.752,164.535,-5.000],[0.00000000,0.95014758,-0.31180053,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.875,182.350,-5.000],[0.00000000,0.95286672,-0.30338921,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.798,185.489,-5.000],[0.00000000,0.95313123,-0.30255719,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,0.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,5.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,6.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,15.000],[0.00000000,0.95376595,-0.30055033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_440()
    MoveL [[60.611,121.312,6.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.611,121.312,5.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.611,121.312,0.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.546,129.041,-5.000],[0.00000000,0.56762549,-0.82328689,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.351,129.775,-5.000],[0.00000000,0.56782662,-0.82314818,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.151,148.399,-5.000],[0.00000000,0.57484754,-0.81826053,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.585,166.700,-5.000],[0.00000000,0.58429821,-0.81153904,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.655,184.677,-5.000],[0.00000000,0.59144913,-0.80634231,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.409,185.395,-5.000],[0.00000000,0.59165717,-0.80618968,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,0.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,5.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,6.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,15.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_441()
    MoveL [[30.572,200.919,6.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.572,200.919,5.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.572,200.919,0.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.665,206.693,-3.653],[0.00000000,0.58602627,-0.81029206,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.283,208.814,-5.000],[0.00000000,0.58943065,-0.80781898,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.316,214.183,-5.000],[0.00000000,0.59800200,-0.80149461,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.548,217.699,-5.000],[0.00000000,0.61070556,-0.79185776,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.718,221.061,-5.000],[0.00000000,0.62168460,-0.78326768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.826,224.270,-5.000],[0.00000000,0.63335786,-0.77385904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.875,227.325,-5.000],[0.00000000,0.64576445,-0.76353669,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.863,230.227,-5.000],[0.00000000,0.65893992,-0.75219558,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.793,232.973,-5.000],[0.00000000,0.67291366,-0.73972103,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.665,235.566,-5.000],[0.00000000,0.68770559,-0.72598968,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[21.422,236.066,-5.000],[0.00000000,0.69008475,-0.72372856,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[20.480,238.005,-3.653],[0.00000000,0.69923553,-0.71489137,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,0.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,5.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,6.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,15.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_442()
    MoveL [[36.391,201.832,6.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.391,201.832,5.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.391,201.832,0.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.485,207.607,-3.653],[0.00000000,0.58603209,-0.81028785,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.103,209.728,-5.000],[0.00000000,0.58931838,-0.80790089,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.086,215.367,-5.000],[0.00000000,0.59800968,-0.80148888,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.285,219.032,-5.000],[0.00000000,0.61070977,-0.79185452,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.416,222.554,-5.000],[0.00000000,0.62168966,-0.78326367,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.477,225.933,-5.000],[0.00000000,0.63336394,-0.77385407,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.469,229.170,-5.000],[0.00000000,0.64577173,-0.76353053,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.390,232.264,-5.000],[0.00000000,0.65894860,-0.75218797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.240,235.216,-5.000],[0.00000000,0.67292395,-0.73971167,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.017,238.027,-5.000],[0.00000000,0.68771767,-0.72597824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[26.662,238.757,-5.000],[0.00000000,0.69088909,-0.72296076,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[25.720,240.695,-3.653],[0.00000000,0.69924200,-0.71488504,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,0.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,5.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,6.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,15.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_443()
    MoveL [[0.100,166.022,6.000],[0.00000000,0.64692417,-0.76255434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,166.022,5.000],[0.00000000,0.64692417,-0.76255434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,166.022,0.000],[0.00000000,0.64692417,-0.76255434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.746,163.751,-1.476],[0.00000000,0.65791297,-0.75309397,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.393,161.479,-2.952],[0.00000000,0.66871068,-0.74352271,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.430,158.371,-5.000],[0.00000000,0.67771461,-0.73532503,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.201,153.061,-5.000],[0.00000000,0.69267412,-0.72125069,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.972,147.752,-5.000],[0.00000000,0.70713684,-0.70707673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.743,142.443,-5.000],[0.00000000,0.72113892,-0.69279048,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.514,137.133,-5.000],[0.00000000,0.73471174,-0.67837943,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.443,134.349,-3.166],[0.00000000,0.74166643,-0.67076890,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,0.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,5.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,6.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,15.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_444()
    MoveL [[0.100,190.425,6.000],[0.00000000,0.55727702,-0.83032663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,190.425,5.000],[0.00000000,0.55727702,-0.83032663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,190.425,0.000],[0.00000000,0.55727702,-0.83032663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.055,186.541,-2.500],[0.00000000,0.57194545,-0.82029166,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.010,182.656,-5.000],[0.00000000,0.58613022,-0.81021686,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.224,177.721,-5.000],[0.00000000,0.60351630,-0.79735066,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.437,172.786,-5.000],[0.00000000,0.62025330,-0.78440158,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.651,167.851,-5.000],[0.00000000,0.63639849,-0.77136046,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.864,162.916,-5.000],[0.00000000,0.65200030,-0.75821871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.761,159.664,-5.000],[0.00000000,0.66230865,-0.74923110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.658,156.412,-5.000],[0.00000000,0.67240174,-0.74018639,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.554,153.161,-5.000],[0.00000000,0.68228905,-0.73108252,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.451,149.909,-5.000],[0.00000000,0.69197923,-0.72191741,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.348,146.657,-5.000],[0.00000000,0.70148014,-0.71268900,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.245,143.406,-5.000],[0.00000000,0.71079899,-0.70339520,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.038,136.902,-5.000],[0.00000000,0.72891631,-0.68460281,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[14.425,135.500,-4.091],[0.00000000,0.73273588,-0.68051313,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,0.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,5.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,6.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,15.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_445()
    MoveL [[4.960,200.598,6.000],[0.00000000,0.93783576,-0.34707936,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.960,200.598,5.000],[0.00000000,0.93783576,-0.34707936,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.960,200.598,0.000],[0.00000000,0.93783576,-0.34707936,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[6.801,192.813,-5.000],[0.00000000,0.93452778,-0.35589018,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.976,192.074,-5.000],[0.00000000,0.93420964,-0.35672447,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[7.646,188.609,-5.000],[0.00000000,0.92860861,-0.37106072,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.316,185.144,-5.000],[0.00000000,0.92290197,-0.38503500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.986,181.679,-5.000],[0.00000000,0.91709200,-0.39867563,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.656,178.214,-5.000],[0.00000000,0.91118047,-0.41200745,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.326,174.748,-5.000],[0.00000000,0.90516876,-0.42505236,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.995,171.283,-5.000],[0.00000000,0.89905789,-0.43782978,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.665,167.818,-5.000],[0.00000000,0.89284854,-0.45035706,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.335,164.353,-5.000],[0.00000000,0.88654115,-0.46264974,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.696,158.144,-5.000],[0.00000000,0.87616816,-0.48200555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.057,151.935,-5.000],[0.00000000,0.86557634,-0.50077699,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.418,145.726,-5.000],[0.00000000,0.85475856,-0.51902582,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.779,139.518,-5.000],[0.00000000,0.84370617,-0.53680527,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[17.865,139.125,-4.749],[0.00000000,0.84299867,-0.53791564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[18.407,136.651,-3.166],[0.00000000,0.84701304,-0.53157211,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.110,134.218,-1.583],[0.00000000,0.85560903,-0.51762263,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,0.000],[0.00000000,0.85560903,-0.51762263,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,5.000],[0.00000000,0.85560903,-0.51762263,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,6.000],[0.00000000,0.85560903,-0.51762263,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,15.000],[0.00000000,0.85560903,-0.51762263,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_446()
    MoveL [[13.010,135.009,6.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.010,135.009,5.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.010,135.009,0.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.504,133.363,-2.414],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[17.048,133.106,-2.790],[0.00000000,0.95369647,-0.30077075,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[17.592,132.850,-3.166],[0.00000000,0.95820210,-0.28609220,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[18.735,132.474,-3.918],[0.00000000,0.96437636,-0.26453400,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[19.878,132.099,-4.670],[0.00000000,0.96404803,-0.26572805,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[20.385,131.948,-5.000],[0.00000000,0.96387270,-0.26636333,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[22.304,131.377,-5.000],[0.00000000,0.96318974,-0.26882247,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.870,130.685,-5.000],[0.00000000,0.96195430,-0.27321040,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.577,130.022,-5.000],[0.00000000,0.96105670,-0.27635127,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.419,128.788,-5.000],[0.00000000,0.95600036,-0.29336548,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.832,127.675,-5.000],[0.00000000,0.95026629,-0.31143857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.820,126.685,-5.000],[0.00000000,0.94293243,-0.33298413,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.601,126.253,-5.000],[0.00000000,0.93524046,-0.35401312,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.383,125.820,-5.000],[0.00000000,0.92688805,-0.37533791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.131,125.695,-5.000],[0.00000000,0.92646586,-0.37637880,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,0.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,5.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,6.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,15.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_447()
    MoveL [[9.904,131.890,6.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.904,131.890,5.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.904,131.890,0.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.825,129.100,-4.091],[0.00000000,0.95037120,-0.31111829,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[17.152,128.504,-5.000],[0.00000000,0.94970759,-0.31313813,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[18.144,128.058,-5.000],[0.00000000,0.94920031,-0.31467250,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[20.608,127.048,-5.000],[0.00000000,0.94897348,-0.31535587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.216,126.071,-5.000],[0.00000000,0.94825976,-0.31749555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.969,125.127,-5.000],[0.00000000,0.94805006,-0.31812117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.909,123.336,-5.000],[0.00000000,0.94333881,-0.33183110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.428,121.677,-5.000],[0.00000000,0.93801252,-0.34660138,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.525,120.148,-5.000],[0.00000000,0.93091272,-0.36524171,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.362,119.449,-5.000],[0.00000000,0.92591267,-0.37773763,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.200,118.750,-5.000],[0.00000000,0.92054557,-0.39063520,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.473,118.202,-5.000],[0.00000000,0.92095706,-0.38966407,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.363,116.883,0.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.363,116.883,5.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.363,116.883,6.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.363,116.883,15.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_448()
    MoveL [[9.476,127.509,6.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.476,127.509,5.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.476,127.509,0.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[12.835,125.927,-2.321],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[14.058,125.350,-3.166],[0.00000000,0.94285632,-0.33319959,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[14.646,125.017,-3.588],[0.00000000,0.93825223,-0.34595196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[15.234,124.683,-4.011],[0.00000000,0.93347305,-0.35864754,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[16.410,124.017,-4.856],[0.00000000,0.93383311,-0.35770899,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[16.615,123.910,-5.000],[0.00000000,0.93386793,-0.35761809,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[18.912,122.719,-5.000],[0.00000000,0.93423487,-0.35665838,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.563,121.457,-5.000],[0.00000000,0.93405052,-0.35714091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.362,120.231,-5.000],[0.00000000,0.93453298,-0.35587653,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.400,117.884,-5.000],[0.00000000,0.93022443,-0.36699117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.023,115.678,-5.000],[0.00000000,0.92535639,-0.37909833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.230,113.610,-5.000],[0.00000000,0.91854262,-0.39532197,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.123,112.645,-5.000],[0.00000000,0.91448251,-0.40462542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.017,111.680,-5.000],[0.00000000,0.91429515,-0.40504862,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[52.766,111.555,-5.000],[0.00000000,0.91576865,-0.40170608,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.974,111.018,-2.967],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,0.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,5.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,6.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,15.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_449()
    MoveL [[67.419,106.428,6.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[67.419,106.428,5.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[67.419,106.428,0.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[66.577,108.816,-1.583],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.734,111.204,-3.166],[0.00000000,0.85943331,-0.51124786,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.100,113.656,-4.749],[0.00000000,0.85451707,-0.51942332,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[64.999,114.045,-5.000],[0.00000000,0.85500230,-0.51862421,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[64.414,116.307,-5.000],[0.00000000,0.85782303,-0.51394519,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.207,121.534,-5.000],[0.00000000,0.86254746,-0.50597616,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.170,126.952,-5.000],[0.00000000,0.87010198,-0.49287174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.133,132.369,-5.000],[0.00000000,0.87769518,-0.47921934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.319,138.043,-5.000],[0.00000000,0.88504060,-0.46551384,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.505,143.717,-5.000],[0.00000000,0.89250103,-0.45104536,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.209,146.684,-5.000],[0.00000000,0.89872895,-0.43850460,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.914,149.651,-5.000],[0.00000000,0.90488402,-0.42565821,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.618,152.618,-5.000],[0.00000000,0.91096612,-0.41248119,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.322,155.585,-5.000],[0.00000000,0.91697487,-0.39894498,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.215,156.336,-5.000],[0.00000000,0.91733691,-0.39811180,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,0.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,5.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,6.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,15.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_450()
    MoveL [[64.003,103.653,6.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.003,103.653,5.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.003,103.653,0.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.825,109.825,-4.091],[0.00000000,0.86846541,-0.49574976,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[61.361,111.204,-5.000],[0.00000000,0.87038659,-0.49236896,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[60.108,114.922,-5.000],[0.00000000,0.87555255,-0.48312289,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.502,120.162,-5.000],[0.00000000,0.87960982,-0.47569587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.065,125.614,-5.000],[0.00000000,0.88644296,-0.46283786,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.628,131.066,-5.000],[0.00000000,0.89331114,-0.44943876,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.415,136.801,-5.000],[0.00000000,0.89991146,-0.43607266,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.202,142.537,-5.000],[0.00000000,0.90661960,-0.42194893,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.214,148.556,-5.000],[0.00000000,0.91487732,-0.40373196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.225,154.575,-5.000],[0.00000000,0.92318317,-0.38436030,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.758,157.860,-5.000],[0.00000000,0.92257718,-0.38581258,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,0.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,5.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,6.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,15.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_451()
    MoveL [[59.601,103.669,6.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.601,103.669,5.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.601,103.669,0.000],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.758,106.058,-1.583],[0.00000000,0.87022133,-0.49266097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.916,108.446,-3.166],[0.00000000,0.87683694,-0.48078787,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.945,110.785,-4.749],[0.00000000,0.88858793,-0.45870632,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[56.790,111.156,-5.000],[0.00000000,0.88897429,-0.45795711,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[55.801,113.538,-5.000],[0.00000000,0.89145384,-0.45311153,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.798,118.789,-5.000],[0.00000000,0.89489628,-0.44627418,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.961,124.275,-5.000],[0.00000000,0.90105837,-0.43369784,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.124,129.762,-5.000],[0.00000000,0.90725242,-0.42058656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.512,135.559,-5.000],[0.00000000,0.91316903,-0.40758105,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.900,141.356,-5.000],[0.00000000,0.91918653,-0.39382244,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.098,149.294,-5.000],[0.00000000,0.92878212,-0.37062619,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.128,153.565,-5.000],[0.00000000,0.92888126,-0.37037765,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.021,154.317,-5.000],[0.00000000,0.92756170,-0.37367004,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.511,157.901,-2.737],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,0.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,5.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,6.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,15.000],[0.00000000,0.92110683,-0.38930991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_452()
    MoveL [[43.409,131.729,6.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.409,131.729,5.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.409,131.729,0.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.224,136.982,-3.365],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.649,139.533,-5.000],[0.00000000,0.93148514,-0.36377938,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.482,140.273,-5.000],[0.00000000,0.93014357,-0.36719604,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.219,141.940,-5.000],[0.00000000,0.92334021,-0.38398288,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[40.956,143.607,-5.000],[0.00000000,0.91628862,-0.40051861,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[40.431,146.940,-5.000],[0.00000000,0.90986154,-0.41491201,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.912,149.955,-5.000],[0.00000000,0.90355778,-0.42846626,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.393,152.970,-5.000],[0.00000000,0.89722515,-0.44157335,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.881,155.666,-5.000],[0.00000000,0.89124913,-0.45351405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.370,158.362,-5.000],[0.00000000,0.88525541,-0.46510522,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.365,163.116,-5.000],[0.00000000,0.87432046,-0.48534908,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.383,167.229,-5.000],[0.00000000,0.86379504,-0.50384336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[36.213,167.870,-5.000],[0.00000000,0.86274985,-0.50563099,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[35.902,169.044,-4.241],[0.00000000,0.86085210,-0.50885525,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[35.666,169.871,-3.703],[0.00000000,0.85905879,-0.51187694,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.548,170.285,-3.435],[0.00000000,0.86736001,-0.49768124,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.430,170.699,-3.166],[0.00000000,0.87543020,-0.48334457,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.245,171.087,-2.897],[0.00000000,0.88519622,-0.46521786,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.061,171.476,-2.628],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,0.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,5.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,6.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,15.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_453()
    MoveL [[50.964,130.809,6.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.964,130.809,5.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.964,130.809,0.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.205,138.613,-5.000],[0.00000000,0.93659839,-0.35040470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.475,141.850,-5.000],[0.00000000,0.93684093,-0.34975574,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.688,145.192,-5.000],[0.00000000,0.93117019,-0.36458480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.901,148.534,-5.000],[0.00000000,0.92545830,-0.37884948,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.337,154.586,-5.000],[0.00000000,0.91561722,-0.40205112,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.783,160.006,-5.000],[0.00000000,0.90695817,-0.42122069,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.237,164.794,-5.000],[0.00000000,0.90005001,-0.43578663,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.701,168.951,-5.000],[0.00000000,0.89403293,-0.44800124,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.937,170.792,-5.000],[0.00000000,0.89450740,-0.44705315,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[39.775,171.150,-5.000],[0.00000000,0.89409756,-0.44787226,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[39.175,172.475,-4.091],[0.00000000,0.89259553,-0.45085831,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,0.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,5.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,6.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,15.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_454()
    MoveL [[57.394,134.882,6.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.394,134.882,5.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.394,134.882,0.000],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.240,140.002,-3.280],[0.00000000,0.93601182,-0.35196857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.635,142.686,-5.000],[0.00000000,0.94149832,-0.33701768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.468,143.427,-5.000],[0.00000000,0.94296967,-0.33287867,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.420,146.777,-5.000],[0.00000000,0.94315190,-0.33236198,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.372,150.128,-5.000],[0.00000000,0.93904090,-0.34380546,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.282,156.202,-5.000],[0.00000000,0.93141917,-0.36394826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.195,161.650,-5.000],[0.00000000,0.92522997,-0.37940677,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.040,164.320,-5.000],[0.00000000,0.92186744,-0.38750539,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.109,166.473,-5.000],[0.00000000,0.92106782,-0.38940219,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.065,168.572,-5.000],[0.00000000,0.91961435,-0.39282241,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.020,170.672,-5.000],[0.00000000,0.91786707,-0.39688794,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[44.425,171.732,-5.000],[0.00000000,0.91911254,-0.39399511,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[43.972,172.539,-4.422],[0.00000000,0.92006695,-0.39176117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[43.446,173.395,-3.794],[0.00000000,0.92066694,-0.39034906,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[43.183,173.823,-3.480],[0.00000000,0.91363647,-0.40653217,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[42.920,174.251,-3.166],[0.00000000,0.90632465,-0.42258210,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[42.705,174.705,-2.852],[0.00000000,0.90053785,-0.43477762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[42.490,175.159,-2.538],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,0.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,5.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,6.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,15.000],[0.00000000,0.89458696,-0.44689392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_455()
    MoveL [[47.409,157.040,6.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.409,157.040,5.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.409,157.040,0.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.511,158.453,-1.583],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.613,159.866,-3.166],[0.00000000,0.40491042,-0.91435636,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[52.603,160.655,-3.957],[0.00000000,0.41985758,-0.90759000,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[53.593,161.444,-4.749],[0.00000000,0.43470694,-0.90057197,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[53.907,161.695,-5.000],[0.00000000,0.43658486,-0.89966308,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[55.918,163.299,-5.000],[0.00000000,0.44858877,-0.89373828,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.929,164.902,-5.000],[0.00000000,0.46058838,-0.88761385,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.349,167.659,-5.000],[0.00000000,0.47967346,-0.87744708,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.768,170.416,-5.000],[0.00000000,0.49877784,-0.86672987,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.450,173.413,-5.000],[0.00000000,0.51777000,-0.85551986,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.131,176.409,-5.000],[0.00000000,0.53683529,-0.84368707,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.074,179.645,-5.000],[0.00000000,0.55588298,-0.83126056,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.017,182.880,-5.000],[0.00000000,0.57507074,-0.81810369,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.222,186.356,-5.000],[0.00000000,0.58878413,-0.80829032,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.428,189.831,-5.000],[0.00000000,0.60290156,-0.79781559,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[89.037,190.283,-5.000],[0.00000000,0.60200033,-0.79849584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,0.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,5.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,6.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,15.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_456()
    MoveL [[48.493,152.774,6.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.493,152.774,5.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.493,152.774,0.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.925,156.425,-4.091],[0.00000000,0.38771740,-0.92177829,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[55.127,157.244,-5.000],[0.00000000,0.39502018,-0.91867244,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[57.877,159.119,-5.000],[0.00000000,0.41171249,-0.91131379,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.628,160.993,-5.000],[0.00000000,0.42839214,-0.90359293,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.242,163.518,-5.000],[0.00000000,0.44907885,-0.89349213,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.857,166.042,-5.000],[0.00000000,0.46977567,-0.88278583,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.734,168.807,-5.000],[0.00000000,0.49017248,-0.87162546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.612,171.572,-5.000],[0.00000000,0.51063547,-0.85979731,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.752,174.578,-5.000],[0.00000000,0.53093493,-0.84741259,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.893,177.583,-5.000],[0.00000000,0.55137021,-0.83426069,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.296,180.829,-5.000],[0.00000000,0.57145793,-0.82063136,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.700,184.075,-5.000],[0.00000000,0.59178629,-0.80609490,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.365,186.053,-5.000],[0.00000000,0.59198227,-0.80595098,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,0.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,5.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,6.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,15.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_457()
    MoveL [[52.033,150.159,6.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.033,150.159,5.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.033,150.159,0.000],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[54.135,151.572,-1.583],[0.00000000,0.38621569,-0.92240850,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.237,152.984,-3.166],[0.00000000,0.37062339,-0.92878324,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.430,154.252,-4.749],[0.00000000,0.36640527,-0.93045536,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[58.778,154.454,-5.000],[0.00000000,0.36851514,-0.92962175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[61.052,155.769,-5.000],[0.00000000,0.38229186,-0.92404163,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.326,157.084,-5.000],[0.00000000,0.39606397,-0.91822292,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.136,159.376,-5.000],[0.00000000,0.41832735,-0.90829633,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.945,161.668,-5.000],[0.00000000,0.44059448,-0.89770625,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.019,164.202,-5.000],[0.00000000,0.46237873,-0.88668253,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.093,166.736,-5.000],[0.00000000,0.48422437,-0.87494386,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.431,169.511,-5.000],[0.00000000,0.50576378,-0.86267201,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.769,172.286,-5.000],[0.00000000,0.52743641,-0.84959451,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.539,174.102,-5.000],[0.00000000,0.54022254,-0.84152220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.310,175.918,-5.000],[0.00000000,0.55308757,-0.83312312,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.141,177.119,-5.000],[0.00000000,0.56689854,-0.82378762,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.972,178.319,-5.000],[0.00000000,0.58065371,-0.81415064,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.582,178.771,-5.000],[0.00000000,0.58270776,-0.81268177,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[100.489,180.929,-2.737],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,0.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,5.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,6.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,15.000],[0.00000000,0.59245461,-0.80560383,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_458()
    MoveL [[161.162,179.842,6.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.162,179.842,5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.162,179.842,0.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.126,173.568,-5.000],[0.00000000,0.72364133,-0.69017623,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[166.597,172.973,-5.000],[0.00000000,0.72389326,-0.68991198,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[169.170,169.830,-5.000],[0.00000000,0.73243671,-0.68083512,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.890,166.723,-5.000],[0.00000000,0.74341543,-0.66882995,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.758,163.653,-5.000],[0.00000000,0.75388446,-0.65700702,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.774,160.619,-5.000],[0.00000000,0.76385196,-0.64539150,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.939,157.621,-5.000],[0.00000000,0.77332919,-0.63400471,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.253,154.659,-5.000],[0.00000000,0.78232990,-0.62286430,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.718,151.735,-5.000],[0.00000000,0.79086982,-0.61198442,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.333,148.849,-5.000],[0.00000000,0.80088044,-0.59882429,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.015,143.190,-5.000],[0.00000000,0.81380539,-0.58113750,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.302,137.686,-5.000],[0.00000000,0.82407998,-0.56647347,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.944,137.281,-5.000],[0.00000000,0.82436166,-0.56606347,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,0.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,5.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,6.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,15.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_459()
    MoveL [[153.952,177.401,6.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.952,177.401,5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.952,177.401,0.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[158.916,171.127,-5.000],[0.00000000,0.72303966,-0.69080652,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.975,168.525,-5.000],[0.00000000,0.72389210,-0.68991320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.700,165.197,-5.000],[0.00000000,0.73243444,-0.68083757,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.574,161.915,-5.000],[0.00000000,0.74341323,-0.66883240,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.597,158.679,-5.000],[0.00000000,0.75388236,-0.65700943,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.767,155.489,-5.000],[0.00000000,0.76384998,-0.64539384,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.086,152.345,-5.000],[0.00000000,0.77332733,-0.63400697,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.554,149.247,-5.000],[0.00000000,0.78232818,-0.62286646,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.170,146.195,-5.000],[0.00000000,0.79086824,-0.61198646,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.934,143.189,-5.000],[0.00000000,0.80087702,-0.59882886,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.908,137.315,-5.000],[0.00000000,0.81380060,-0.58114420,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.475,131.625,-5.000],[0.00000000,0.82407784,-0.56647658,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.281,129.853,-5.000],[0.00000000,0.82503071,-0.56508789,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,0.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,5.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,6.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,15.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_460()
    MoveL [[149.919,170.947,6.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.919,170.947,5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.919,170.947,0.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.882,164.673,-5.000],[0.00000000,0.72363932,-0.69017833,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[155.353,164.077,-5.000],[0.00000000,0.72389107,-0.68991428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[158.231,160.564,-5.000],[0.00000000,0.73243240,-0.68083976,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.258,157.106,-5.000],[0.00000000,0.74341125,-0.66883460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.435,153.704,-5.000],[0.00000000,0.75388046,-0.65701161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.761,150.359,-5.000],[0.00000000,0.76384818,-0.64539597,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.234,147.069,-5.000],[0.00000000,0.77332564,-0.63400903,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.854,143.834,-5.000],[0.00000000,0.78232660,-0.62286844,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.622,140.654,-5.000],[0.00000000,0.79086678,-0.61198835,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.535,137.529,-5.000],[0.00000000,0.80087384,-0.59883310,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.801,131.440,-5.000],[0.00000000,0.81379614,-0.58115044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.648,125.564,-5.000],[0.00000000,0.82407584,-0.56647949,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.289,125.159,-5.000],[0.00000000,0.82435789,-0.56606897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,0.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,5.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,6.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,15.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_461()
    MoveL [[199.498,139.689,6.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.498,139.689,5.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.498,139.689,0.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.121,147.680,-5.000],[0.00000000,0.47348981,-0.88079930,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[199.085,148.438,-5.000],[0.00000000,0.47341509,-0.88083946,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[198.629,158.980,-5.000],[0.00000000,0.47094017,-0.88216515,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.232,170.017,-5.000],[0.00000000,0.46784648,-0.88380975,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.895,181.547,-5.000],[0.00000000,0.46500303,-0.88530909,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.617,193.570,-5.000],[0.00000000,0.46299785,-0.88635940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.601,194.329,-5.000],[0.00000000,0.46294224,-0.88638845,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,0.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,5.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,6.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,15.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_462()
    MoveL [[192.459,136.794,6.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.459,136.794,5.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.459,136.794,0.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.082,144.785,-5.000],[0.00000000,0.47366794,-0.88070352,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.925,148.100,-5.000],[0.00000000,0.47341520,-0.88083940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.466,158.697,-5.000],[0.00000000,0.47094035,-0.88216506,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.067,169.783,-5.000],[0.00000000,0.46784661,-0.88380968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.729,181.359,-5.000],[0.00000000,0.46500314,-0.88530903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.450,193.425,-5.000],[0.00000000,0.46299790,-0.88635938,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.383,196.743,-5.000],[0.00000000,0.46280973,-0.88645764,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,0.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,5.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,6.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,15.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_463()
    MoveL [[185.178,139.013,6.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.178,139.013,5.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.178,139.013,0.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[184.801,147.004,-5.000],[0.00000000,0.47348999,-0.88079920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.765,147.762,-5.000],[0.00000000,0.47341529,-0.88083935,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.304,158.414,-5.000],[0.00000000,0.47094052,-0.88216496,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.903,169.550,-5.000],[0.00000000,0.46784675,-0.88380961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.563,181.172,-5.000],[0.00000000,0.46500324,-0.88530898,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.283,193.280,-5.000],[0.00000000,0.46299795,-0.88635935,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.268,194.039,-5.000],[0.00000000,0.46294233,-0.88638840,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,0.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,5.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,6.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,15.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_464()
    MoveL [[155.145,187.195,6.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.145,187.195,5.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.145,187.195,0.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.445,191.231,-2.737],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.039,194.567,-5.000],[0.00000000,0.95946502,-0.28182775,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[151.744,195.267,-5.000],[0.00000000,0.95860156,-0.28475087,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[151.038,197.339,-5.000],[0.00000000,0.95291324,-0.30324306,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.332,199.412,-5.000],[0.00000000,0.94691744,-0.32147684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.440,202.029,-5.000],[0.00000000,0.94213189,-0.33524245,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.548,204.646,-5.000],[0.00000000,0.93721853,-0.34874264,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.913,209.658,-5.000],[0.00000000,0.92805177,-0.37245123,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.278,214.671,-5.000],[0.00000000,0.91849213,-0.39543926,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.605,220.008,-5.000],[0.00000000,0.90870595,-0.41743682,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.932,225.346,-5.000],[0.00000000,0.89856210,-0.43884639,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.219,231.012,-5.000],[0.00000000,0.88820729,-0.45944293,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.506,236.677,-5.000],[0.00000000,0.87751526,-0.47954871,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.877,242.249,-5.000],[0.00000000,0.86783397,-0.49685431,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.185,248.036,-1.232],[0.00000000,0.85751346,-0.51446153,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[135.000,248.666,-0.821],[0.00000000,0.86502566,-0.50172761,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[134.774,249.283,-0.411],[0.00000000,0.87336811,-0.48706072,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,0.000],[0.00000000,0.87336811,-0.48706072,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,5.000],[0.00000000,0.87336811,-0.48706072,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,6.000],[0.00000000,0.87336811,-0.48706072,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,15.000],[0.00000000,0.87336811,-0.48706072,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_465()
    MoveL [[162.745,187.620,6.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.745,187.620,5.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.745,187.620,0.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[159.638,194.992,-5.000],[0.00000000,0.96301949,-0.26943175,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.350,198.050,-5.000],[0.00000000,0.96283556,-0.27008829,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.423,200.309,-5.000],[0.00000000,0.95908435,-0.28312049,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.496,202.568,-5.000],[0.00000000,0.95521418,-0.29591532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.569,204.826,-5.000],[0.00000000,0.95122844,-0.30848736,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.642,207.085,-5.000],[0.00000000,0.94713014,-0.32084964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.692,209.513,-5.000],[0.00000000,0.94280694,-0.33333928,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.743,211.941,-5.000],[0.00000000,0.93836774,-0.34563851,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.845,216.798,-5.000],[0.00000000,0.92914999,-0.36970297,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.902,221.993,-5.000],[0.00000000,0.91967291,-0.39268530,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.960,227.188,-5.000],[0.00000000,0.90978738,-0.41507460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.973,232.721,-5.000],[0.00000000,0.89981430,-0.43627311,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.987,238.255,-5.000],[0.00000000,0.88947582,-0.45698223,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.560,242.346,-5.000],[0.00000000,0.88253769,-0.47024166,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.242,246.123,-2.500],[0.00000000,0.87600133,-0.48230868,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,0.000],[0.00000000,0.86933831,-0.49421747,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,5.000],[0.00000000,0.86933831,-0.49421747,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,6.000],[0.00000000,0.86933831,-0.49421747,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,15.000],[0.00000000,0.86933831,-0.49421747,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_466()
    MoveL [[168.357,192.762,6.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.357,192.762,5.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.357,192.762,0.000],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.656,196.798,-2.737],[0.00000000,0.96346107,-0.26784840,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.250,200.134,-5.000],[0.00000000,0.96635350,-0.25721763,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[164.956,200.833,-5.000],[0.00000000,0.96694500,-0.25498504,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[163.043,204.773,-5.000],[0.00000000,0.96483325,-0.26286269,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.889,207.149,-5.000],[0.00000000,0.96070295,-0.27757854,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.735,209.525,-5.000],[0.00000000,0.95640622,-0.29203964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.654,211.875,-5.000],[0.00000000,0.95231485,-0.30511705,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.573,214.225,-5.000],[0.00000000,0.94808950,-0.31800363,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.492,216.575,-5.000],[0.00000000,0.94373291,-0.33070863,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.411,218.925,-5.000],[0.00000000,0.93924755,-0.34324049,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.200,223.977,-5.000],[0.00000000,0.93011250,-0.36727475,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.988,229.029,-5.000],[0.00000000,0.92051309,-0.39071173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.727,234.431,-5.000],[0.00000000,0.91083694,-0.41276637,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.467,239.833,-5.000],[0.00000000,0.90075456,-0.43432847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.391,242.486,-5.000],[0.00000000,0.89630364,-0.44344084,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.888,246.193,-2.500],[0.00000000,0.88996612,-0.45602664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,0.000],[0.00000000,0.88349021,-0.46844962,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,5.000],[0.00000000,0.88349021,-0.46844962,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,6.000],[0.00000000,0.88349021,-0.46844962,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,15.000],[0.00000000,0.88349021,-0.46844962,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_467()
    MoveL [[127.579,234.436,6.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.579,234.436,5.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.579,234.436,0.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.748,234.837,-3.653],[0.00000000,0.96156753,-0.27456855,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.599,234.994,-5.000],[0.00000000,0.96129801,-0.27551068,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.153,235.319,-5.000],[0.00000000,0.96073755,-0.27745874,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.984,235.898,-5.000],[0.00000000,0.95974820,-0.28086188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.242,236.575,-5.000],[0.00000000,0.95889336,-0.28376668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.924,237.348,-5.000],[0.00000000,0.95814748,-0.28627504,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.176,238.009,-5.000],[0.00000000,0.95776267,-0.28755984,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.031,238.219,-3.653],[0.00000000,0.95764001,-0.28796807,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,0.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,5.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,6.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,15.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_468()
    MoveL [[127.983,240.313,6.000],[0.00000000,0.97835642,0.20692682,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.983,240.313,5.000],[0.00000000,0.97835642,0.20692682,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.983,240.313,0.000],[0.00000000,0.97835642,0.20692682,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.152,240.713,-3.653],[0.00000000,0.97858164,0.20585909,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.003,240.871,-5.000],[0.00000000,0.97878442,0.20489280,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.606,241.192,-5.000],[0.00000000,0.97919628,0.20291536,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.479,241.768,-5.000],[0.00000000,0.97990923,0.19944400,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.772,242.441,-5.000],[0.00000000,0.98050862,0.19647608,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.485,243.212,-5.000],[0.00000000,0.98101941,0.19390958,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.763,243.871,-5.000],[0.00000000,0.98127833,0.19259499,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.619,244.081,-3.653],[0.00000000,0.98136058,0.19217545,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,0.000],[0.00000000,0.98146624,0.19163513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,5.000],[0.00000000,0.98146624,0.19163513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,6.000],[0.00000000,0.98146624,0.19163513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,15.000],[0.00000000,0.98146624,0.19163513,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_469()
    MoveL [[103.966,238.812,6.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.966,238.812,5.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.966,238.812,0.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.681,233.863,-5.000],[0.00000000,0.99981730,0.01911467,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.085,233.393,-5.000],[0.00000000,0.99981649,0.01915676,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[88.433,226.554,-5.000],[0.00000000,0.99978523,0.02072409,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.422,220.163,-5.000],[0.00000000,0.99973399,0.02306389,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.052,214.224,-5.000],[0.00000000,0.99966702,0.02580395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.325,208.736,-5.000],[0.00000000,0.99960427,0.02813027,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[65.738,208.254,-5.000],[0.00000000,0.99960220,0.02820345,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,0.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,5.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,6.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,15.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_470()
    MoveL [[101.542,246.027,6.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.542,246.027,5.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.542,246.027,0.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.257,241.078,-5.000],[0.00000000,0.99981921,0.01901438,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.650,239.025,-5.000],[0.00000000,0.99981649,0.01915681,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.976,232.167,-5.000],[0.00000000,0.99978523,0.02072421,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.939,225.757,-5.000],[0.00000000,0.99973399,0.02306408,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.539,219.792,-5.000],[0.00000000,0.99966701,0.02580426,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.775,214.275,-5.000],[0.00000000,0.99960426,0.02813046,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.211,212.169,-5.000],[0.00000000,0.99959726,0.02837799,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,0.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,5.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,6.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,15.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_471()
    MoveL [[95.001,249.900,6.000],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.001,249.900,5.000],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.001,249.900,0.000],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[88.670,245.008,-5.000],[0.00000000,0.99986087,0.01668049,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[88.215,244.657,-5.000],[0.00000000,0.99985775,0.01686670,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[79.519,237.781,-5.000],[0.00000000,0.99978523,0.02072432,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.455,231.350,-5.000],[0.00000000,0.99973398,0.02306426,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.025,225.361,-5.000],[0.00000000,0.99966701,0.02580456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.225,219.814,-5.000],[0.00000000,0.99960425,0.02813065,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[56.639,219.332,-5.000],[0.00000000,0.99960219,0.02820380,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[50.457,214.255,0.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.457,214.255,5.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.457,214.255,6.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.457,214.255,15.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_472()
    MoveL [[61.034,196.617,6.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.034,196.617,5.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.034,196.617,0.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.917,200.451,-2.737],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.167,203.620,-5.000],[0.00000000,0.76132360,0.64837209,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[56.800,204.285,-5.000],[0.00000000,0.76368144,0.64559327,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.012,208.283,-5.000],[0.00000000,0.76264111,0.64682187,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.790,213.253,-5.000],[0.00000000,0.74760472,0.66414395,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.568,218.224,-5.000],[0.00000000,0.73274935,0.68049863,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.111,221.809,-5.000],[0.00000000,0.72324853,0.69058784,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.653,225.394,-5.000],[0.00000000,0.71382141,0.70032778,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.196,228.979,-5.000],[0.00000000,0.70445287,0.70975077,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.739,232.565,-5.000],[0.00000000,0.69512891,0.71888511,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.917,237.511,-5.000],[0.00000000,0.68075452,0.73251162,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.095,242.458,-5.000],[0.00000000,0.66634290,0.74564545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.797,245.981,-2.654],[0.00000000,0.65604365,0.75472295,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[39.308,247.309,-1.769],[0.00000000,0.63981703,0.76852727,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[38.738,248.604,-0.885],[0.00000000,0.62795465,0.77824993,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[38.168,249.900,0.000],[0.00000000,0.62795465,0.77824993,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.168,249.900,5.000],[0.00000000,0.62795465,0.77824993,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.168,249.900,6.000],[0.00000000,0.62795465,0.77824993,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.168,249.900,15.000],[0.00000000,0.62795465,0.77824993,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_473()
    MoveL [[68.546,197.842,6.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.546,197.842,5.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[68.546,197.842,0.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.679,204.845,-5.000],[0.00000000,0.75204783,0.65910853,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.075,207.750,-5.000],[0.00000000,0.75292083,0.65811110,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.322,211.064,-5.000],[0.00000000,0.74200343,0.67039608,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.570,214.378,-5.000],[0.00000000,0.73123399,0.68212671,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.817,217.692,-5.000],[0.00000000,0.72058867,0.69336279,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.064,221.007,-5.000],[0.00000000,0.71004660,0.70415469,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.402,224.438,-5.000],[0.00000000,0.70030336,0.71384536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.739,227.869,-5.000],[0.00000000,0.69064742,0.72319164,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.414,234.732,-5.000],[0.00000000,0.67153359,0.74097411,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.672,238.663,-5.000],[0.00000000,0.65816447,0.75287418,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.930,242.595,-5.000],[0.00000000,0.64475047,0.76439312,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.527,245.760,-2.836],[0.00000000,0.63390934,0.77340736,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.125,248.925,-0.673],[0.00000000,0.62302337,0.78220322,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,0.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,5.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,6.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,15.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_474()
    MoveL [[73.584,203.548,6.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.584,203.548,5.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.584,203.548,0.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.717,210.551,-5.000],[0.00000000,0.74232457,0.67004047,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[69.350,211.215,-5.000],[0.00000000,0.74159723,0.67084540,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[67.403,214.359,-5.000],[0.00000000,0.72761355,0.68598726,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.455,217.502,-5.000],[0.00000000,0.71367851,0.70047340,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.508,220.646,-5.000],[0.00000000,0.69977406,0.71436424,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.560,223.789,-5.000],[0.00000000,0.68588438,0.72771053,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.693,227.067,-5.000],[0.00000000,0.67579883,0.73708611,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.825,230.344,-5.000],[0.00000000,0.66581164,0.74611987,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.089,236.898,-5.000],[0.00000000,0.64606446,0.76328285,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.961,242.825,-5.000],[0.00000000,0.62593664,0.77987391,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.093,246.363,-2.500],[0.00000000,0.61391258,0.78937402,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,0.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,5.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,6.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,15.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_475()
    MoveL [[50.901,249.900,6.000],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.901,249.900,5.000],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.901,249.900,0.000],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.127,247.427,-2.080],[0.00000000,0.62083617,0.78394033,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.138,243.854,-5.000],[0.00000000,0.62675568,0.77921584,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.330,240.067,-5.000],[0.00000000,0.63299104,0.77415912,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.855,233.103,-5.000],[0.00000000,0.64543433,0.76381576,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.702,226.532,-5.000],[0.00000000,0.66007077,0.75120342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.873,220.348,-5.000],[0.00000000,0.67490510,0.73790454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.705,217.399,-5.000],[0.00000000,0.68698772,0.72666903,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[76.283,216.405,-5.000],[0.00000000,0.68975778,0.72404020,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[77.368,214.543,-3.653],[0.00000000,0.69492214,0.71908499,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,0.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,5.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,6.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,15.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_476()
    MoveL [[44.848,247.992,6.000],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.848,247.992,5.000],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.848,247.992,0.000],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[48.673,243.573,-3.653],[0.00000000,0.62468176,0.78087944,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.062,241.925,-5.000],[0.00000000,0.62657884,0.77935804,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.772,236.335,-5.000],[0.00000000,0.63298643,0.77416289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.179,229.520,-5.000],[0.00000000,0.64542681,0.76382212,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.892,223.131,-5.000],[0.00000000,0.66005809,0.75121456,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.910,217.174,-5.000],[0.00000000,0.67489413,0.73791457,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.658,214.360,-5.000],[0.00000000,0.68698062,0.72667573,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[71.148,213.519,-5.000],[0.00000000,0.68945829,0.72432539,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[72.232,211.657,-3.653],[0.00000000,0.69491810,0.71908889,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,0.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,5.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,6.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,15.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_477()
    MoveL [[62.120,197.075,6.000],[0.00000000,0.99789505,0.06484954,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.120,197.075,5.000],[0.00000000,0.99789505,0.06484954,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.120,197.075,0.000],[0.00000000,0.99789505,0.06484954,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[67.599,195.039,-3.653],[0.00000000,0.99814361,0.06090426,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.607,194.257,-5.000],[0.00000000,0.99865725,0.05180445,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[70.335,193.973,-5.000],[0.00000000,0.99882296,0.04850451,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[72.902,192.872,-5.000],[0.00000000,0.99952624,0.03077816,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.299,191.736,-5.000],[0.00000000,0.99993581,0.01132999,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.526,190.568,-5.000],[0.00000000,0.99994973,-0.01002647,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.583,189.368,-5.000],[0.00000000,0.99943924,-0.03348427,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.469,188.140,-5.000],[0.00000000,0.99844439,-0.05575668,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[82.349,187.516,-5.000],[0.00000000,0.99734665,-0.07279883,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[83.187,186.885,-5.000],[0.00000000,0.99618916,-0.08721907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[83.982,186.249,-5.000],[0.00000000,0.99475439,-0.10229225,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.736,185.606,-5.000],[0.00000000,0.99300998,-0.11803041,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[85.448,184.958,-5.000],[0.00000000,0.99092166,-0.13444054,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[85.862,184.555,-5.000],[0.00000000,0.98943111,-0.14500372,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[86.118,184.305,-4.777],[0.00000000,0.98845366,-0.15152344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[86.748,183.648,-4.207],[0.00000000,0.98556928,-0.16927253,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[87.337,182.985,-3.653],[0.00000000,0.98312172,-0.18295270,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,0.000],[0.00000000,0.98224612,-0.18759679,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,5.000],[0.00000000,0.98224612,-0.18759679,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,6.000],[0.00000000,0.98224612,-0.18759679,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,15.000],[0.00000000,0.98224612,-0.18759679,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_478()
    MoveL [[64.172,202.596,6.000],[0.00000000,0.91284911,-0.40829707,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.172,202.596,5.000],[0.00000000,0.91284911,-0.40829707,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.172,202.596,0.000],[0.00000000,0.91284911,-0.40829707,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.651,200.561,-3.653],[0.00000000,0.91122559,-0.41190766,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.659,199.779,-5.000],[0.00000000,0.90766485,-0.41969575,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[72.564,199.426,-5.000],[0.00000000,0.90603713,-0.42319820,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[75.323,198.242,-5.000],[0.00000000,0.89838559,-0.43920761,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.926,197.008,-5.000],[0.00000000,0.88967022,-0.45660366,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.376,195.723,-5.000],[0.00000000,0.87971367,-0.47550380,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.671,194.384,-5.000],[0.00000000,0.86831178,-0.49601880,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.812,192.990,-5.000],[0.00000000,0.85704304,-0.51524482,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[85.825,192.272,-5.000],[0.00000000,0.84812614,-0.52979435,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[86.798,191.539,-5.000],[0.00000000,0.84037256,-0.54200918,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[87.733,190.791,-5.000],[0.00000000,0.83206900,-0.55467214,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[88.629,190.027,-5.000],[0.00000000,0.82318122,-0.56777872,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[89.485,189.248,-5.000],[0.00000000,0.81367568,-0.58131909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[90.301,188.453,-5.000],[0.00000000,0.80352040,-0.59527722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[90.353,188.400,-5.000],[0.00000000,0.80280778,-0.59623793,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[91.077,187.642,-4.345],[0.00000000,0.79268603,-0.60963010,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[91.813,186.815,-3.653],[0.00000000,0.78414332,-0.62057978,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,0.000],[0.00000000,0.78120801,-0.62427081,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,5.000],[0.00000000,0.78120801,-0.62427081,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,6.000],[0.00000000,0.78120801,-0.62427081,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,15.000],[0.00000000,0.78120801,-0.62427081,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_479()
    MoveL [[82.740,178.161,6.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.740,178.161,5.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.740,178.161,0.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.804,183.676,-3.653],[0.00000000,0.65037488,-0.75961340,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.118,185.718,-5.000],[0.00000000,0.64768903,-0.76190480,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.851,189.491,-5.000],[0.00000000,0.64270767,-0.76611151,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.026,195.443,-5.000],[0.00000000,0.63015163,-0.77647210,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.764,207.759,-5.000],[0.00000000,0.61307806,-0.79002233,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.469,218.515,-5.000],[0.00000000,0.60113411,-0.79914816,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.019,220.623,-3.653],[0.00000000,0.59877795,-0.80091508,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,0.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,5.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,6.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,15.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_480()
    MoveL [[77.182,176.209,6.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.182,176.209,5.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.182,176.209,0.000],[0.00000000,0.65295183,-0.75739944,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[75.246,181.724,-3.653],[0.00000000,0.65037534,-0.75961300,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.560,183.767,-5.000],[0.00000000,0.64775758,-0.76184652,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.242,187.690,-5.000],[0.00000000,0.64270857,-0.76611075,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.372,193.790,-5.000],[0.00000000,0.63015377,-0.77647037,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.034,206.392,-5.000],[0.00000000,0.61308132,-0.79001981,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.681,217.420,-5.000],[0.00000000,0.60108724,-0.79918341,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.231,219.527,-3.653],[0.00000000,0.59877951,-0.80091391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,0.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,5.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,6.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,15.000],[0.00000000,0.59411885,-0.80437727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_481()
    MoveL [[56.529,225.154,6.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.529,225.154,5.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.529,225.154,0.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.478,219.405,-3.653],[0.00000000,0.43170301,-0.90201581,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.040,217.294,-5.000],[0.00000000,0.42684260,-0.90432593,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.113,212.821,-5.000],[0.00000000,0.41649738,-0.90913692,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.371,205.938,-5.000],[0.00000000,0.39755549,-0.91757813,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.249,198.757,-5.000],[0.00000000,0.38029258,-0.92486623,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.431,193.324,-5.000],[0.00000000,0.37151808,-0.92842572,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.748,191.281,-3.653],[0.00000000,0.36820898,-0.92974305,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,0.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,5.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,6.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,15.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_482()
    MoveL [[62.323,224.095,6.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.323,224.095,5.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.323,224.095,0.000],[0.00000000,0.43700978,-0.89945675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.272,218.345,-3.653],[0.00000000,0.43170831,-0.90201327,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.835,216.235,-5.000],[0.00000000,0.42703734,-0.90423399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.853,211.497,-5.000],[0.00000000,0.41650679,-0.90913260,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.051,204.377,-5.000],[0.00000000,0.39756272,-0.91757500,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.867,196.985,-5.000],[0.00000000,0.38029813,-0.92486395,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.986,191.363,-5.000],[0.00000000,0.37143968,-0.92845709,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.302,189.319,-3.653],[0.00000000,0.36821139,-0.92974210,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,0.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,5.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,6.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,15.000],[0.00000000,0.36436509,-0.93125619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_483()
    MoveL [[0.100,182.234,6.000],[0.00000000,0.20712985,0.97831346,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,182.234,5.000],[0.00000000,0.20712985,0.97831346,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,182.234,0.000],[0.00000000,0.20712985,0.97831346,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.553,181.624,-0.475],[0.00000000,0.21137726,0.97740455,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[1.005,181.013,-0.950],[0.00000000,0.20150388,0.97948772,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[1.492,180.430,-1.425],[0.00000000,0.19105545,0.98157925,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[5.096,176.114,-4.939],[0.00000000,0.21649157,0.97628449,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[5.159,176.040,-5.000],[0.00000000,0.21687633,0.97619909,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[7.377,173.413,-5.000],[0.00000000,0.23028969,0.97312212,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.595,170.786,-5.000],[0.00000000,0.24347463,0.96990727,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.050,167.905,-5.000],[0.00000000,0.25683732,0.96645465,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.506,165.024,-5.000],[0.00000000,0.26999978,0.96286038,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.167,161.924,-5.000],[0.00000000,0.28313221,0.95908089,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.829,158.825,-5.000],[0.00000000,0.29609330,0.95515902,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.648,154.407,-5.000],[0.00000000,0.32098437,0.94708449,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.567,152.187,-3.166],[0.00000000,0.33335269,0.94280220,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,0.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,5.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,6.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,15.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_484()
    MoveL [[0.100,193.525,6.000],[0.00000000,0.17911983,0.98382726,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,193.525,5.000],[0.00000000,0.17911983,0.98382726,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,193.525,0.000],[0.00000000,0.17911983,0.98382726,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.855,189.328,-3.138],[0.00000000,0.20387458,0.97899701,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.573,186.893,-5.000],[0.00000000,0.21450171,0.97672361,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.131,184.684,-5.000],[0.00000000,0.22383911,0.97462611,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.828,179.593,-5.000],[0.00000000,0.24802134,0.96875457,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.946,174.053,-5.000],[0.00000000,0.27222553,0.96223348,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.484,168.066,-5.000],[0.00000000,0.29636033,0.95507620,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.444,161.632,-5.000],[0.00000000,0.32037710,0.94729009,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.929,155.896,-5.000],[0.00000000,0.34088276,0.94010582,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[28.825,154.750,-4.091],[0.00000000,0.34493211,0.93862764,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,0.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,5.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,6.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,15.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_485()
    MoveL [[1.114,204.788,6.000],[0.00000000,0.17597982,0.98439377,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.114,204.788,5.000],[0.00000000,0.17597982,0.98439377,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.114,204.788,0.000],[0.00000000,0.17597982,0.98439377,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.592,199.562,-3.924],[0.00000000,0.17597982,0.98439377,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.547,198.129,-5.000],[0.00000000,0.18912223,0.98195355,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[5.967,197.497,-5.000],[0.00000000,0.19490453,0.98082222,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.573,196.415,-5.000],[0.00000000,0.21269278,0.97711912,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[7.179,195.332,-5.000],[0.00000000,0.23031222,0.97311679,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[8.391,193.167,-5.000],[0.00000000,0.23990767,0.97079571,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.256,188.355,-5.000],[0.00000000,0.25938176,0.96577487,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.560,183.071,-5.000],[0.00000000,0.27993634,0.96001857,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.296,177.321,-5.000],[0.00000000,0.30115124,0.95357639,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.463,171.109,-5.000],[0.00000000,0.32277078,0.94647716,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.059,164.439,-5.000],[0.00000000,0.34463542,0.93873661,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.392,159.712,-5.000],[0.00000000,0.36005459,0.93293124,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[30.624,159.383,-4.749],[0.00000000,0.36111740,0.93252036,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[32.083,157.313,-3.166],[0.00000000,0.35653315,0.93428267,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.649,155.323,-1.583],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,0.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,5.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,6.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,15.000],[0.00000000,0.34420596,0.93889417,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_486()
    MoveL [[71.574,164.382,6.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.574,164.382,5.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.574,164.382,0.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.332,163.376,-3.653],[0.00000000,0.94490994,-0.32733041,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.448,162.969,-5.000],[0.00000000,0.94375323,-0.33065062,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.733,161.760,-5.000],[0.00000000,0.94024888,-0.34048796,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.433,159.968,-5.000],[0.00000000,0.93283813,-0.36029574,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.435,157.995,-5.000],[0.00000000,0.92486078,-0.38030585,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.676,156.939,-5.000],[0.00000000,0.91801555,-0.39654440,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.744,155.836,-5.000],[0.00000000,0.91160036,-0.41107759,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.640,154.685,-5.000],[0.00000000,0.90424792,-0.42700784,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.365,153.483,-5.000],[0.00000000,0.89578207,-0.44449351,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.920,152.230,-5.000],[0.00000000,0.88599124,-0.46370197,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[115.414,151.958,-5.000],[0.00000000,0.88430315,-0.46691321,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[117.304,150.922,-3.653],[0.00000000,0.87775117,-0.47911677,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,0.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,5.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,6.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,15.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_487()
    MoveL [[70.560,158.579,6.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.560,158.579,5.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.560,158.579,0.000],[0.00000000,0.94630349,-0.32327961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[76.318,157.574,-3.653],[0.00000000,0.94491139,-0.32732623,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.434,157.167,-5.000],[0.00000000,0.94372603,-0.33072826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.513,155.997,-5.000],[0.00000000,0.94025281,-0.34047710,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.972,154.261,-5.000],[0.00000000,0.93284495,-0.36027808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.689,152.369,-5.000],[0.00000000,0.92486693,-0.38029089,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.769,151.366,-5.000],[0.00000000,0.91801955,-0.39653512,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.661,150.326,-5.000],[0.00000000,0.91160582,-0.41106549,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.366,149.251,-5.000],[0.00000000,0.90425540,-0.42699199,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.882,148.141,-5.000],[0.00000000,0.89579238,-0.44447273,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.209,147.000,-5.000],[0.00000000,0.88600547,-0.46367478,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[112.456,146.864,-5.000],[0.00000000,0.88506346,-0.46547038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[114.346,145.828,-3.653],[0.00000000,0.87775955,-0.47910143,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,0.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,5.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,6.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,15.000],[0.00000000,0.87479629,-0.48449091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_488()
    MoveL [[202.539,90.532,6.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.539,90.532,5.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.539,90.532,0.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.329,85.011,-5.000],[0.00000000,0.77268194,-0.63479337,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.878,84.488,-5.000],[0.00000000,0.77316042,-0.63421051,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[212.410,81.346,-5.000],[0.00000000,0.78490057,-0.61962173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.943,78.205,-5.000],[0.00000000,0.79613418,-0.60512013,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.441,72.178,-5.000],[0.00000000,0.80870849,-0.58820964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.375,66.408,-5.000],[0.00000000,0.81939149,-0.57323432,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.745,60.895,-5.000],[0.00000000,0.82822980,-0.56038861,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.553,55.638,-5.000],[0.00000000,0.83518581,-0.54996787,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.800,50.638,-5.000],[0.00000000,0.84167776,-0.53998013,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.715,48.234,-5.000],[0.00000000,0.84197627,-0.53951456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[244.717,48.231,-5.000],[0.00000000,0.84197772,-0.53951229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[245.603,47.063,-4.084],[0.00000000,0.84265878,-0.53844794,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[246.491,45.893,-3.166],[0.00000000,0.83457216,-0.55089863,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[247.273,44.650,-2.248],[0.00000000,0.82228264,-0.56907931,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,0.000],[0.00000000,0.82228264,-0.56907931,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,5.000],[0.00000000,0.82228264,-0.56907931,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,6.000],[0.00000000,0.82228264,-0.56907931,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,15.000],[0.00000000,0.82228264,-0.56907931,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_489()
    MoveL [[205.634,97.486,6.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.634,97.486,5.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.634,97.486,0.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.424,91.965,-5.000],[0.00000000,0.76637764,-0.64239032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.825,89.675,-5.000],[0.00000000,0.76586484,-0.64300159,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.700,82.974,-5.000],[0.00000000,0.78162605,-0.62374732,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.006,76.527,-5.000],[0.00000000,0.79360700,-0.60843071,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.743,70.334,-5.000],[0.00000000,0.80356476,-0.59521733,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.911,64.395,-5.000],[0.00000000,0.81151326,-0.58433400,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.510,58.709,-5.000],[0.00000000,0.81737083,-0.57611190,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.452,54.743,-5.000],[0.00000000,0.82137478,-0.57038887,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.539,53.278,-3.859],[0.00000000,0.82280700,-0.56832089,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[247.492,51.891,-2.808],[0.00000000,0.82199397,-0.56949619,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[248.341,50.657,-1.872],[0.00000000,0.81802064,-0.57518886,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[249.120,49.379,-0.936],[0.00000000,0.81423590,-0.58053414,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,0.000],[0.00000000,0.81833638,-0.57473957,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,5.000],[0.00000000,0.81833638,-0.57473957,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,6.000],[0.00000000,0.81833638,-0.57473957,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,15.000],[0.00000000,0.81833638,-0.57473957,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_490()
    MoveL [[212.433,100.907,6.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.433,100.907,5.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.433,100.907,0.000],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.603,97.885,-2.737],[0.00000000,0.76761193,-0.64091492,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.223,95.386,-5.000],[0.00000000,0.76026062,-0.64961819,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[218.772,94.862,-5.000],[0.00000000,0.75870698,-0.65143205,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.770,91.670,-5.000],[0.00000000,0.75966134,-0.65031888,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.457,87.743,-5.000],[0.00000000,0.76719817,-0.64141014,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.571,80.876,-5.000],[0.00000000,0.77861118,-0.62750668,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.111,74.260,-5.000],[0.00000000,0.78788173,-0.61582658,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.077,67.895,-5.000],[0.00000000,0.79499682,-0.60661359,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.592,64.391,-5.000],[0.00000000,0.79925004,-0.60099865,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[245.550,63.057,-5.000],[0.00000000,0.79855749,-0.60191854,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[246.467,61.780,-4.018],[0.00000000,0.79787806,-0.60281888,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[248.183,59.063,-2.009],[0.00000000,0.79707892,-0.60387515,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,0.000],[0.00000000,0.80508849,-0.59315472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,5.000],[0.00000000,0.80508849,-0.59315472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,6.000],[0.00000000,0.80508849,-0.59315472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,15.000],[0.00000000,0.80508849,-0.59315472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_491()
    MoveL [[223.874,70.736,6.000],[0.00000000,0.98001091,-0.19894377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.874,70.736,5.000],[0.00000000,0.98001091,-0.19894377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.874,70.736,0.000],[0.00000000,0.98001091,-0.19894377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.050,70.240,-3.653],[0.00000000,0.98032763,-0.19737713,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.904,70.044,-5.000],[0.00000000,0.98060602,-0.19598939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.100,69.512,-5.000],[0.00000000,0.98134904,-0.19223439,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.850,68.742,-5.000],[0.00000000,0.98286257,-0.18433982,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.303,67.929,-5.000],[0.00000000,0.98461991,-0.17471014,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.461,67.076,-5.000],[0.00000000,0.98667338,-0.16271335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.330,66.184,-5.000],[0.00000000,0.98908046,-0.14737653,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.027,65.700,-5.000],[0.00000000,0.99014266,-0.14006254,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.918,65.256,-3.653],[0.00000000,0.99106792,-0.13335811,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,0.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,5.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,6.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,15.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_492()
    MoveL [[223.374,76.606,6.000],[0.00000000,0.98001091,-0.19894377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.374,76.606,5.000],[0.00000000,0.98001091,-0.19894377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.374,76.606,0.000],[0.00000000,0.98001091,-0.19894377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[217.550,76.110,-3.653],[0.00000000,0.98032777,-0.19737645,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.404,75.913,-5.000],[0.00000000,0.98060351,-0.19600194,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.522,75.375,-5.000],[0.00000000,0.98134941,-0.19223253,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.179,74.594,-5.000],[0.00000000,0.98286318,-0.18433654,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.518,73.767,-5.000],[0.00000000,0.98462099,-0.17470403,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.535,72.893,-5.000],[0.00000000,0.98667540,-0.16270112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.226,71.970,-5.000],[0.00000000,0.98908444,-0.14734982,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.691,71.437,-5.000],[0.00000000,0.99019315,-0.13970514,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.582,70.994,-3.653],[0.00000000,0.99107041,-0.13333961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,0.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,5.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,6.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,15.000],[0.00000000,0.99177489,-0.12799443,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_493()
    MoveL [[210.298,115.959,6.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.298,115.959,5.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.298,115.959,0.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.900,122.503,-5.000],[0.00000000,0.98562041,0.16897456,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.337,123.124,-5.000],[0.00000000,0.98552896,0.16950714,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.261,132.010,-5.000],[0.00000000,0.98230458,0.18729044,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.972,141.524,-5.000],[0.00000000,0.97776552,0.20970119,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.466,151.666,-5.000],[0.00000000,0.97307947,0.23046983,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.742,162.437,-5.000],[0.00000000,0.96832487,0.24969372,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.795,173.836,-5.000],[0.00000000,0.96471984,0.26327861,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.091,174.536,-5.000],[0.00000000,0.96461679,0.26365592,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,0.000],[0.00000000,0.96352162,0.26763051,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,5.000],[0.00000000,0.96352162,0.26763051,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,6.000],[0.00000000,0.96352162,0.26763051,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,15.000],[0.00000000,0.96352162,0.26763051,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_494()
    MoveL [[214.689,109.742,6.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.689,109.742,5.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.689,109.742,0.000],[0.00000000,0.98656687,0.16335792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.291,116.286,-5.000],[0.00000000,0.98583764,0.16770258,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.200,119.000,-5.000],[0.00000000,0.98552955,0.16950373,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.319,128.179,-5.000],[0.00000000,0.98230579,0.18728410,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.199,137.974,-5.000],[0.00000000,0.97776668,0.20969579,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.839,148.384,-5.000],[0.00000000,0.97308055,0.23046529,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.239,159.409,-5.000],[0.00000000,0.96832584,0.24968993,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.769,165.115,-5.000],[0.00000000,0.96707270,0.25450028,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.095,170.361,-1.413],[0.00000000,0.96589933,0.25891791,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[249.400,171.050,-0.942],[0.00000000,0.96058243,0.27799530,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[249.650,171.761,-0.471],[0.00000000,0.95488878,0.29696366,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,0.000],[0.00000000,0.95488878,0.29696366,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,5.000],[0.00000000,0.95488878,0.29696366,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,6.000],[0.00000000,0.95488878,0.29696366,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,15.000],[0.00000000,0.95488878,0.29696366,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_495()
    MoveL [[222.025,107.712,6.000],[0.00000000,0.70114982,0.71301397,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.025,107.712,5.000],[0.00000000,0.70114982,0.71301397,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.025,107.712,0.000],[0.00000000,0.70114982,0.71301397,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[226.627,114.256,-5.000],[0.00000000,0.69708166,0.71699174,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[227.063,114.876,-5.000],[0.00000000,0.69669452,0.71736792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[233.378,124.348,-5.000],[0.00000000,0.68362034,0.72983781,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.426,134.423,-5.000],[0.00000000,0.66675307,0.74527870,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.211,145.101,-5.000],[0.00000000,0.64916037,0.76065157,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.441,147.664,-5.000],[0.00000000,0.64669758,0.76274651,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,0.000],[0.00000000,0.63972964,0.76860002,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,5.000],[0.00000000,0.63972964,0.76860002,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,6.000],[0.00000000,0.63972964,0.76860002,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,15.000],[0.00000000,0.63972964,0.76860002,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_496()
    MoveL [[249.900,143.153,6.000],[0.00000000,0.76618407,0.64262117,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,143.153,5.000],[0.00000000,0.76618407,0.64262117,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,143.153,0.000],[0.00000000,0.76618407,0.64262117,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[247.176,140.430,-2.407],[0.00000000,0.78149362,0.62391323,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.453,137.707,-4.814],[0.00000000,0.79590232,0.60542505,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[244.243,137.496,-5.000],[0.00000000,0.79699330,0.60398815,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[241.352,134.590,-5.000],[0.00000000,0.81154287,0.58429287,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.460,131.684,-5.000],[0.00000000,0.82522527,0.56480373,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.770,128.903,-5.000],[0.00000000,0.83760675,0.54627368,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.079,126.122,-5.000],[0.00000000,0.84931054,0.52789356,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.310,123.160,-5.000],[0.00000000,0.86244775,0.50614611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[230.036,122.867,-4.749],[0.00000000,0.86370845,0.50399177,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[228.306,121.017,-3.166],[0.00000000,0.85705233,0.51522936,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[227.563,119.992,-2.374],[0.00000000,0.84893406,0.52849879,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[226.819,118.966,-1.583],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,0.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,5.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,6.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,15.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_497()
    MoveL [[249.900,153.843,6.000],[0.00000000,0.73482904,0.67825237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.843,5.000],[0.00000000,0.73482904,0.67825237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.843,0.000],[0.00000000,0.73482904,0.67825237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.675,148.925,-4.052],[0.00000000,0.73536417,0.67767214,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[244.683,147.778,-5.000],[0.00000000,0.74146435,0.67099226,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[242.123,144.817,-5.000],[0.00000000,0.75655186,0.65393370,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.563,141.856,-5.000],[0.00000000,0.77078210,0.63709885,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.818,138.555,-5.000],[0.00000000,0.78477860,0.61977621,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.072,135.254,-5.000],[0.00000000,0.79794675,0.60272795,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.637,132.186,-5.000],[0.00000000,0.80976842,0.58674962,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.201,129.119,-5.000],[0.00000000,0.82098713,0.57094669,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.512,126.866,-5.000],[0.00000000,0.82988908,0.55792842,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.823,124.614,-5.000],[0.00000000,0.83846781,0.54495112,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[224.950,123.450,-4.091],[0.00000000,0.84278294,0.53825358,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,0.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,5.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,6.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,15.000],[0.00000000,0.84061035,0.54164032,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_498()
    MoveL [[246.076,160.236,6.000],[0.00000000,0.99396745,0.10967546,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.076,160.236,5.000],[0.00000000,0.99396745,0.10967546,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.076,160.236,0.000],[0.00000000,0.99396745,0.10967546,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.184,156.947,-2.737],[0.00000000,0.99396745,0.10967546,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.793,154.229,-5.000],[0.00000000,0.99180545,0.12775741,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[240.292,153.659,-5.000],[0.00000000,0.99131048,0.13154286,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[238.996,151.893,-5.000],[0.00000000,0.98775112,0.15603755,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.701,150.128,-5.000],[0.00000000,0.98363255,0.18018604,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.188,148.067,-5.000],[0.00000000,0.98009261,0.19854088,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.674,146.005,-5.000],[0.00000000,0.97627173,0.21654911,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.427,144.210,-5.000],[0.00000000,0.97235676,0.23350017,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.179,142.415,-5.000],[0.00000000,0.96819755,0.25018694,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.932,140.619,-5.000],[0.00000000,0.96380048,0.26662451,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.684,138.824,-5.000],[0.00000000,0.95917114,0.28282632,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.594,137.147,-5.000],[0.00000000,0.95410262,0.29947987,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.504,135.470,-5.000],[0.00000000,0.94878810,0.31591318,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.413,133.792,-5.000],[0.00000000,0.94323167,0.33213553,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.323,132.115,-5.000],[0.00000000,0.93743687,0.34815529,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.212,130.259,-5.000],[0.00000000,0.93052093,0.36623872,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.101,128.402,-5.000],[0.00000000,0.92330458,0.38406855,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[222.894,128.057,-4.749],[0.00000000,0.92193037,0.38735565,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[221.594,125.883,-3.166],[0.00000000,0.92372992,0.38304443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.107,123.833,-1.583],[0.00000000,0.93194694,0.36259468,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,0.000],[0.00000000,0.93194694,0.36259468,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,5.000],[0.00000000,0.93194694,0.36259468,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,6.000],[0.00000000,0.93194694,0.36259468,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,15.000],[0.00000000,0.93194694,0.36259468,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_499()
    MoveL [[204.503,109.818,6.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.503,109.818,5.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.503,109.818,0.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.758,115.211,-3.653],[0.00000000,0.94141717,0.33724428,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.594,117.197,-5.000],[0.00000000,0.94162197,0.33667205,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.736,122.281,-5.000],[0.00000000,0.94214468,0.33520651,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.502,128.739,-5.000],[0.00000000,0.94325058,0.33208183,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.056,134.586,-5.000],[0.00000000,0.94458247,0.32827422,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.400,139.822,-5.000],[0.00000000,0.94621716,0.32353219,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.631,142.494,-5.000],[0.00000000,0.94704971,0.32108699,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.534,144.451,-3.653],[0.00000000,0.94765555,0.31929447,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,0.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,5.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,6.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,15.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_500()
    MoveL [[209.938,107.546,6.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.938,107.546,5.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.938,107.546,0.000],[0.00000000,0.94119436,0.33786561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.192,112.939,-3.653],[0.00000000,0.94141713,0.33724440,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.029,114.925,-5.000],[0.00000000,0.94162278,0.33666979,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.158,119.979,-5.000],[0.00000000,0.94214457,0.33520683,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.909,126.401,-5.000],[0.00000000,0.94325038,0.33208239,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.444,132.205,-5.000],[0.00000000,0.94458211,0.32827526,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.764,137.388,-5.000],[0.00000000,0.94621645,0.32353429,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.964,139.992,-5.000],[0.00000000,0.94704011,0.32111529,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.866,141.949,-3.653],[0.00000000,0.94765507,0.31929589,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,0.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,5.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,6.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,15.000],[0.00000000,0.94819132,0.31769989,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_501()
    MoveL [[188.861,179.821,6.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.861,179.821,5.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.861,179.821,0.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.883,182.353,-1.583],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.905,184.886,-3.166],[0.00000000,0.76853430,0.63980859,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.787,187.416,-4.749],[0.00000000,0.76558690,0.64333249,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.768,187.817,-5.000],[0.00000000,0.76652129,0.64221889,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.518,193.161,-5.000],[0.00000000,0.77885544,0.62720347,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.268,198.504,-5.000],[0.00000000,0.79102369,0.61178553,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.950,205.062,-5.000],[0.00000000,0.80618975,0.59165707,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.632,211.620,-5.000],[0.00000000,0.82112690,0.57074567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.472,214.774,-5.000],[0.00000000,0.82850443,0.55998251,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.313,217.927,-5.000],[0.00000000,0.83583166,0.54898583,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.154,221.081,-5.000],[0.00000000,0.84311071,0.53774001,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.995,224.234,-5.000],[0.00000000,0.85034373,0.52622766,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.791,228.104,-5.000],[0.00000000,0.85955379,0.51104529,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.587,231.973,-5.000],[0.00000000,0.86869481,0.49534768,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.472,234.160,-5.000],[0.00000000,0.87767802,0.47925076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.357,236.346,-5.000],[0.00000000,0.88643675,0.46284975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.365,237.105,-5.000],[0.00000000,0.88768766,0.46044611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.401,240.726,-2.737],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,0.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,5.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,6.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,15.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_502()
    MoveL [[192.994,178.305,6.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.994,178.305,5.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.994,178.305,0.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.050,184.850,-4.091],[0.00000000,0.77733149,0.62909121,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.063,186.305,-5.000],[0.00000000,0.78066808,0.62494588,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.116,192.383,-5.000],[0.00000000,0.79445253,0.60732625,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.169,198.460,-5.000],[0.00000000,0.80799543,0.58918876,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.229,205.014,-5.000],[0.00000000,0.82289993,0.56818633,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.259,208.291,-5.000],[0.00000000,0.83024830,0.55739372,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.288,211.568,-5.000],[0.00000000,0.83752971,0.54639178,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.318,214.719,-5.000],[0.00000000,0.84474752,0.53516504,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.348,217.870,-5.000],[0.00000000,0.85190144,0.52370215,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.377,221.022,-5.000],[0.00000000,0.85899291,0.51198748,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.407,224.173,-5.000],[0.00000000,0.86602331,0.50000362,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.436,227.198,-5.000],[0.00000000,0.87298965,0.48773873,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.466,230.224,-5.000],[0.00000000,0.87989767,0.47516323,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.495,233.249,-5.000],[0.00000000,0.88674854,0.46225213,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.525,236.275,-5.000],[0.00000000,0.89354335,0.44897692,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.558,239.593,-5.000],[0.00000000,0.89354966,0.44896438,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,0.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,5.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,6.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,15.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_503()
    MoveL [[197.151,179.749,6.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.151,179.749,5.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.151,179.749,0.000],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.173,182.282,-1.583],[0.00000000,0.77730859,0.62911951,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.195,184.814,-3.166],[0.00000000,0.78598094,0.61825073,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.358,187.342,-4.749],[0.00000000,0.80007665,0.59989779,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.384,187.743,-5.000],[0.00000000,0.80097106,0.59870306,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.727,193.080,-5.000],[0.00000000,0.81275059,0.58261177,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.070,198.417,-5.000],[0.00000000,0.82432551,0.56611612,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.289,201.691,-5.000],[0.00000000,0.83166918,0.55527144,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.507,204.966,-5.000],[0.00000000,0.83893112,0.54423761,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.726,208.241,-5.000],[0.00000000,0.84611265,0.53300411,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.945,211.516,-5.000],[0.00000000,0.85321496,0.52155942,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.163,214.665,-5.000],[0.00000000,0.86025223,0.50986871,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.382,217.813,-5.000],[0.00000000,0.86721165,0.49793971,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.600,220.962,-5.000],[0.00000000,0.87409399,0.48575682,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.819,224.111,-5.000],[0.00000000,0.88089987,0.47330268,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.098,227.973,-5.000],[0.00000000,0.88944697,0.45703839,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.377,231.836,-5.000],[0.00000000,0.89787327,0.44025401,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.693,236.204,-5.000],[0.00000000,0.90043571,0.43498911,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.700,236.963,-5.000],[0.00000000,0.89926050,0.43741348,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.737,240.583,-2.737],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,0.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,5.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,6.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,15.000],[0.00000000,0.89356486,0.44893413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_504()
    MoveL [[105.283,200.615,6.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.283,200.615,5.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.283,200.615,0.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.470,201.221,-3.653],[0.00000000,0.98130320,0.19246826,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.324,201.419,-5.000],[0.00000000,0.98049585,0.19653979,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[95.718,201.568,-5.000],[0.00000000,0.97988040,0.19958558,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[91.284,201.901,-5.000],[0.00000000,0.97831384,0.20712806,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.175,202.216,-5.000],[0.00000000,0.97709136,0.21282027,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.395,202.514,-5.000],[0.00000000,0.97611184,0.21726869,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.944,202.794,-5.000],[0.00000000,0.97530984,0.22084091,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.978,202.977,-5.000],[0.00000000,0.97494572,0.22244289,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.825,203.056,-3.653],[0.00000000,0.97478699,0.22313745,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,0.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,5.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,6.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,15.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_505()
    MoveL [[105.894,206.474,6.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.894,206.474,5.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.894,206.474,0.000],[0.00000000,0.98184579,0.18968092,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.080,207.079,-3.653],[0.00000000,0.98130459,0.19246117,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.934,207.278,-5.000],[0.00000000,0.98052336,0.19640250,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[96.206,207.439,-5.000],[0.00000000,0.97988240,0.19957577,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[91.683,207.778,-5.000],[0.00000000,0.97831466,0.20712416,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.507,208.097,-5.000],[0.00000000,0.97709175,0.21281851,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.673,208.398,-5.000],[0.00000000,0.97611203,0.21726782,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.179,208.680,-5.000],[0.00000000,0.97530995,0.22084045,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.179,208.864,-5.000],[0.00000000,0.97494500,0.22244605,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.025,208.944,-3.653],[0.00000000,0.97478703,0.22313728,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,0.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,5.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,6.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,15.000],[0.00000000,0.97462784,0.22383156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_506()
    MoveL [[6.331,174.166,6.000],[0.00000000,0.87266299,-0.48832296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.331,174.166,5.000],[0.00000000,0.87266299,-0.48832296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.331,174.166,0.000],[0.00000000,0.87266299,-0.48832296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[6.711,168.334,-3.653],[0.00000000,0.87402917,-0.48587344,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.875,166.185,-5.000],[0.00000000,0.87464813,-0.48475835,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.744,154.806,-5.000],[0.00000000,0.87790232,-0.47883976,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.913,142.806,-5.000],[0.00000000,0.88099591,-0.47312388,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.121,140.661,-3.653],[0.00000000,0.88154492,-0.47210015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,0.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,5.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,6.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,15.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_507()
    MoveL [[12.210,174.549,6.000],[0.00000000,0.87266299,-0.48832296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.210,174.549,5.000],[0.00000000,0.87266299,-0.48832296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.210,174.549,0.000],[0.00000000,0.87266299,-0.48832296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[12.589,168.716,-3.653],[0.00000000,0.87402948,-0.48587290,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.753,166.568,-5.000],[0.00000000,0.87465441,-0.48474701,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.612,155.317,-5.000],[0.00000000,0.87790285,-0.47883879,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.770,143.434,-5.000],[0.00000000,0.88099160,-0.47313191,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.979,141.289,-3.653],[0.00000000,0.88154514,-0.47209973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,0.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,5.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,6.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,15.000],[0.00000000,0.88269242,-0.46995117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_508()
    MoveL [[46.851,132.221,6.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.851,132.221,5.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.851,132.221,0.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.034,132.423,-3.013],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.858,132.556,-5.000],[0.00000000,0.93964048,-0.34216338,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[38.100,132.588,-5.000],[0.00000000,0.93853981,-0.34517102,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.185,133.014,-5.000],[0.00000000,0.93962408,-0.34220841,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.270,133.440,-5.000],[0.00000000,0.94519600,-0.32650348,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.639,133.873,-5.000],[0.00000000,0.95029926,-0.31133794,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.008,134.307,-5.000],[0.00000000,0.95504316,-0.29646681,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.660,134.747,-5.000],[0.00000000,0.95931852,-0.28232602,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.312,135.188,-5.000],[0.00000000,0.96330309,-0.26841601,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.247,135.636,-5.000],[0.00000000,0.96685666,-0.25531980,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.183,136.084,-5.000],[0.00000000,0.97017525,-0.24240458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.975,136.446,-5.000],[0.00000000,0.97240759,-0.23328840,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.621,136.995,-2.876],[0.00000000,0.97558678,-0.21961428,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,0.000],[0.00000000,0.98069578,-0.19553971,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,5.000],[0.00000000,0.98069578,-0.19553971,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,6.000],[0.00000000,0.98069578,-0.19553971,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,15.000],[0.00000000,0.98069578,-0.19553971,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_509()
    MoveL [[49.708,139.276,6.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.708,139.276,5.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.708,139.276,0.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[41.715,139.611,-5.000],[0.00000000,0.94400286,-0.32993727,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.400,139.750,-5.000],[0.00000000,0.94394370,-0.33010648,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.492,139.923,-5.000],[0.00000000,0.94997699,-0.31231991,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.583,140.097,-5.000],[0.00000000,0.95552470,-0.29491108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.959,140.278,-5.000],[0.00000000,0.96049257,-0.27830563,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.334,140.459,-5.000],[0.00000000,0.96506933,-0.26199462,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.992,140.647,-5.000],[0.00000000,0.96921985,-0.24619682,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.650,140.835,-5.000],[0.00000000,0.97304183,-0.23062870,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.592,141.030,-5.000],[0.00000000,0.97648324,-0.21559331,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.534,141.225,-5.000],[0.00000000,0.97964520,-0.20073686,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.074,141.405,-5.000],[0.00000000,0.98211617,-0.18827596,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.983,141.630,-3.063],[0.00000000,0.98496116,-0.17277593,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.542,141.840,-1.532],[0.00000000,0.98746139,-0.15786071,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,0.000],[0.00000000,0.98971679,-0.14304079,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,5.000],[0.00000000,0.98971679,-0.14304079,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,6.000],[0.00000000,0.98971679,-0.14304079,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,15.000],[0.00000000,0.98971679,-0.14304079,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_510()
    MoveL [[47.452,146.545,6.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.452,146.545,5.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.452,146.545,0.000],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.600,146.748,-3.035],[0.00000000,0.94414536,-0.32952927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.459,146.880,-5.000],[0.00000000,0.94819547,-0.31768752,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[38.700,146.912,-5.000],[0.00000000,0.94915104,-0.31482106,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.749,146.872,-5.000],[0.00000000,0.95458100,-0.29795154,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[34.798,146.833,-5.000],[0.00000000,0.95967277,-0.28111950,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[30.897,146.754,-5.000],[0.00000000,0.96488275,-0.26268093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.278,146.682,-5.000],[0.00000000,0.96962760,-0.24458602,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.659,146.610,-5.000],[0.00000000,0.97394437,-0.22678703,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.324,146.546,-5.000],[0.00000000,0.97785891,-0.20926527,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.988,146.481,-5.000],[0.00000000,0.98140002,-0.19197394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.936,146.424,-5.000],[0.00000000,0.98458510,-0.17490622,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.884,146.366,-5.000],[0.00000000,0.98743626,-0.15801783,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.097,146.315,-5.000],[0.00000000,0.98998105,-0.14120026,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.346,146.265,-3.281],[0.00000000,0.99218894,-0.12474416,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.930,146.223,-1.770],[0.00000000,0.99407679,-0.10867998,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.514,146.181,-0.260],[0.00000000,0.99569289,-0.09271287,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.444,146.180,-0.216],[0.00000000,0.99395868,-0.10975493,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.375,146.178,-0.173],[0.00000000,0.99193279,-0.12676486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.306,146.187,-0.130],[0.00000000,0.98954948,-0.14419372,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.238,146.195,-0.087],[0.00000000,0.98685995,-0.16157797,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,0.000],[0.00000000,0.98685995,-0.16157797,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,5.000],[0.00000000,0.98685995,-0.16157797,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,6.000],[0.00000000,0.98685995,-0.16157797,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,15.000],[0.00000000,0.98685995,-0.16157797,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_511()
    MoveL [[0.100,149.128,6.000],[0.00000000,0.90365699,-0.42825698,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,149.128,5.000],[0.00000000,0.90365699,-0.42825698,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,149.128,0.000],[0.00000000,0.90365699,-0.42825698,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.052,148.726,-0.646],[0.00000000,0.90526167,-0.42485445,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[5.144,147.070,-3.405],[0.00000000,0.90349992,-0.42858826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.478,146.038,-5.000],[0.00000000,0.90043877,-0.43498278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.743,145.037,-5.000],[0.00000000,0.89742548,-0.44116608,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.909,143.545,-5.000],[0.00000000,0.89505910,-0.44594755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.858,142.626,-3.653],[0.00000000,0.89358917,-0.44888572,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,0.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,5.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,6.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,15.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_512()
    MoveL [[0.100,142.798,6.000],[0.00000000,0.90416178,-0.42719020,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.798,5.000],[0.00000000,0.90416178,-0.42719020,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.798,0.000],[0.00000000,0.90416178,-0.42719020,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.842,141.648,-1.858],[0.00000000,0.90213279,-0.43145850,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.293,139.680,-4.900],[0.00000000,0.89742068,-0.44117584,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[7.438,139.612,-5.000],[0.00000000,0.89731032,-0.44140027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[10.343,138.243,-5.000],[0.00000000,0.89508993,-0.44588566,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.292,137.324,-3.653],[0.00000000,0.89358759,-0.44888888,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,0.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,5.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,6.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,15.000],[0.00000000,0.89244480,-0.45115661,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_513()
    MoveL [[3.508,95.607,6.000],[0.00000000,0.87692678,-0.48062400,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.508,95.607,5.000],[0.00000000,0.87692678,-0.48062400,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.508,95.607,0.000],[0.00000000,0.87692678,-0.48062400,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.990,89.782,-3.653],[0.00000000,0.87792290,-0.47880203,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.185,87.636,-5.000],[0.00000000,0.87918611,-0.47647853,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.512,84.053,-5.000],[0.00000000,0.88128154,-0.47259163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.075,78.988,-5.000],[0.00000000,0.88665868,-0.46242447,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.683,74.579,-5.000],[0.00000000,0.89367143,-0.44872194,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.338,70.816,-5.000],[0.00000000,0.90157108,-0.43263101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[6.559,69.771,-5.000],[0.00000000,0.90613599,-0.42298649,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[6.687,69.169,-4.615],[0.00000000,0.90872001,-0.41740621,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[7.052,67.674,-3.653],[0.00000000,0.91379858,-0.40616764,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,0.000],[0.00000000,0.91564256,-0.40199340,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,5.000],[0.00000000,0.91564256,-0.40199340,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,6.000],[0.00000000,0.91564256,-0.40199340,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,15.000],[0.00000000,0.91564256,-0.40199340,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_514()
    MoveL [[9.378,96.093,6.000],[0.00000000,0.55132145,-0.83429291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.378,96.093,5.000],[0.00000000,0.55132145,-0.83429291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.378,96.093,0.000],[0.00000000,0.55132145,-0.83429291,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.860,90.268,-3.653],[0.00000000,0.55305069,-0.83314760,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.056,88.122,-5.000],[0.00000000,0.55529104,-0.83165610,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.373,84.642,-5.000],[0.00000000,0.55891508,-0.82922490,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.922,79.710,-5.000],[0.00000000,0.56840754,-0.82274715,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.504,75.478,-5.000],[0.00000000,0.58098244,-0.81391609,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.117,71.959,-5.000],[0.00000000,0.59547301,-0.80337532,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[12.261,71.275,-5.000],[0.00000000,0.60167289,-0.79874260,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[12.431,70.473,-4.488],[0.00000000,0.60889824,-0.79324834,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[12.748,69.176,-3.653],[0.00000000,0.61864920,-0.78566734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,0.000],[0.00000000,0.62225545,-0.78281425,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,5.000],[0.00000000,0.62225545,-0.78281425,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,6.000],[0.00000000,0.62225545,-0.78281425,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,15.000],[0.00000000,0.62225545,-0.78281425,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_515()
    MoveL [[47.633,154.722,6.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.633,154.722,5.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.633,154.722,0.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.576,159.037,-3.653],[0.00000000,0.61507414,-0.78846928,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.000,160.654,-5.000],[0.00000000,0.61832752,-0.78592053,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.538,164.668,-5.000],[0.00000000,0.62635946,-0.77953437,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.974,170.123,-5.000],[0.00000000,0.64267744,-0.76613687,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.885,175.400,-5.000],[0.00000000,0.65837024,-0.75269425,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.644,177.970,-5.000],[0.00000000,0.67053250,-0.74188016,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.271,180.494,-5.000],[0.00000000,0.68096279,-0.73231801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.768,182.971,-5.000],[0.00000000,0.69197510,-0.72192137,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[70.078,183.522,-5.000],[0.00000000,0.69393106,-0.72004144,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[71.134,185.401,-3.653],[0.00000000,0.70055561,-0.71359781,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,0.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,5.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,6.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,15.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_516()
    MoveL [[51.982,150.748,6.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.982,150.748,5.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.982,150.748,0.000],[0.00000000,0.61151562,-0.79123236,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.924,155.063,-3.653],[0.00000000,0.61507736,-0.78846676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.349,156.680,-5.000],[0.00000000,0.61823987,-0.78598948,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.031,160.859,-5.000],[0.00000000,0.62636715,-0.77952819,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.624,166.507,-5.000],[0.00000000,0.64268820,-0.76612785,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.703,172.010,-5.000],[0.00000000,0.65837848,-0.75268704,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.550,174.709,-5.000],[0.00000000,0.67053690,-0.74187618,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.267,177.373,-5.000],[0.00000000,0.68096799,-0.73231319,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.856,180.003,-5.000],[0.00000000,0.69198122,-0.72191551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[75.260,180.721,-5.000],[0.00000000,0.69436285,-0.71962506,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[76.316,182.599,-3.653],[0.00000000,0.70055890,-0.71359459,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,0.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,5.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,6.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,15.000],[0.00000000,0.70349241,-0.71070277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_517()
    MoveL [[86.851,191.638,6.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.851,191.638,5.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.851,191.638,0.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[88.949,186.182,-3.653],[0.00000000,0.66791540,-0.74423720,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.764,184.187,-5.000],[0.00000000,0.67181148,-0.74072218,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.115,180.879,-5.000],[0.00000000,0.67823124,-0.73484854,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.200,178.470,-5.000],[0.00000000,0.68948638,-0.72429865,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.284,176.223,-5.000],[0.00000000,0.69959092,-0.71454360,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.366,174.140,-5.000],[0.00000000,0.71070112,-0.70349408,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.446,172.220,-5.000],[0.00000000,0.72294136,-0.69090939,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.520,170.465,-5.000],[0.00000000,0.73644612,-0.67649620,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[97.587,168.876,-5.000],[0.00000000,0.75135517,-0.65989802,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[98.332,167.873,-5.000],[0.00000000,0.76140192,-0.64828012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[98.643,167.453,-4.673],[0.00000000,0.76555085,-0.64337539,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[99.166,166.804,-4.152],[0.00000000,0.77644656,-0.63018310,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[99.685,166.197,-3.653],[0.00000000,0.78329557,-0.62164946,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,0.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,5.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,6.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,15.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_518()
    MoveL [[81.353,189.523,6.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.353,189.523,5.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.353,189.523,0.000],[0.00000000,0.66405994,-0.74767934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.451,184.068,-3.653],[0.00000000,0.66792401,-0.74422947,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.266,182.073,-5.000],[0.00000000,0.67165477,-0.74086427,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.715,178.528,-5.000],[0.00000000,0.67824302,-0.73483767,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.860,175.983,-5.000],[0.00000000,0.68949397,-0.72429142,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.016,173.587,-5.000],[0.00000000,0.69960110,-0.71453362,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.183,171.340,-5.000],[0.00000000,0.71071491,-0.70348015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.364,169.241,-5.000],[0.00000000,0.72296014,-0.69088974,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.560,167.288,-5.000],[0.00000000,0.73647182,-0.67646822,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.773,165.481,-5.000],[0.00000000,0.75139042,-0.65985789,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[93.897,163.968,-5.000],[0.00000000,0.76432781,-0.64482788,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[94.007,163.820,-4.885],[0.00000000,0.76557744,-0.64334375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[94.632,163.043,-4.262],[0.00000000,0.77646047,-0.63016597,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[95.265,162.303,-3.653],[0.00000000,0.78330301,-0.62164008,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,0.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,5.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,6.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.128,157.917,15.000],[0.00000000,0.78563432,-0.61869113,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_519()
    MoveL [[139.232,173.159,6.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.232,173.159,5.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[139.232,173.159,0.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[147.230,173.341,-5.000],[0.00000000,0.95711758,-0.28969974,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.988,173.359,-5.000],[0.00000000,0.95737948,-0.28883306,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.544,173.653,-5.000],[0.00000000,0.96312157,-0.26906662,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.099,173.948,-5.000],[0.00000000,0.96838155,-0.24947378,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.348,174.239,-5.000],[0.00000000,0.97209674,-0.23458033,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.597,174.530,-5.000],[0.00000000,0.97552954,-0.21986842,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.540,174.818,-5.000],[0.00000000,0.97872890,-0.20515785,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.483,175.106,-5.000],[0.00000000,0.98166835,-0.19059711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.119,175.390,-5.000],[0.00000000,0.98439645,-0.17596487,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.755,175.675,-5.000],[0.00000000,0.98687978,-0.16145680,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.085,175.956,-5.000],[0.00000000,0.98916732,-0.14679244,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.416,176.237,-5.000],[0.00000000,0.99121892,-0.13223103,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.439,176.514,-5.000],[0.00000000,0.99308397,-0.11740627,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.463,176.792,-5.000],[0.00000000,0.99471582,-0.10266664,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.181,177.066,-5.000],[0.00000000,0.99616294,-0.08751793,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.899,177.340,-5.000],[0.00000000,0.99737282,-0.07243930,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[200.806,177.555,-5.000],[0.00000000,0.99817794,-0.06033900,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[201.310,177.611,-4.683],[0.00000000,0.99836605,-0.05714220,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[203.722,177.882,-3.166],[0.00000000,0.99796346,-0.06378815,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.147,177.968,-1.649],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,0.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,5.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,6.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.784,178.062,15.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_520()
    MoveL [[136.510,180.267,6.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.510,180.267,5.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.510,180.267,0.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.508,180.449,-5.000],[0.00000000,0.95433020,-0.29875386,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.825,180.525,-5.000],[0.00000000,0.95433882,-0.29872633,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.382,180.631,-5.000],[0.00000000,0.95872270,-0.28434273,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.939,180.736,-5.000],[0.00000000,0.96280961,-0.27018079,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.189,180.838,-5.000],[0.00000000,0.96663833,-0.25614515,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.440,180.941,-5.000],[0.00000000,0.97020367,-0.24229082,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.384,181.040,-5.000],[0.00000000,0.97352886,-0.22856412,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.328,181.138,-5.000],[0.00000000,0.97661688,-0.21498714,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.966,181.234,-5.000],[0.00000000,0.97948867,-0.20149926,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.603,181.329,-5.000],[0.00000000,0.98214310,-0.18813542,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.934,181.421,-5.000],[0.00000000,0.98459984,-0.17482322,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.266,181.513,-5.000],[0.00000000,0.98685410,-0.16161366,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.290,181.602,-5.000],[0.00000000,0.98892504,-0.14841587,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.315,181.691,-5.000],[0.00000000,0.99080434,-0.13530250,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.033,181.776,-5.000],[0.00000000,0.99251116,-0.12215397,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.751,181.861,-5.000],[0.00000000,0.99403363,-0.10907402,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.121,181.976,-5.000],[0.00000000,0.99585192,-0.09098877,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[203.575,182.025,-4.091],[0.00000000,0.99653138,-0.08321785,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,0.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,5.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,6.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.116,182.257,15.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_521()
    MoveL [[138.905,187.492,6.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.905,187.492,5.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.905,187.492,0.000],[0.00000000,0.95430942,-0.29882023,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.903,187.674,-5.000],[0.00000000,0.95146606,-0.30775371,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.662,187.691,-5.000],[0.00000000,0.95119195,-0.30859986,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[156.779,187.525,-5.000],[0.00000000,0.95678651,-0.29079130,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.031,187.438,-5.000],[0.00000000,0.96069249,-0.27761472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.283,187.351,-5.000],[0.00000000,0.96435282,-0.26461981,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.173,187.171,-5.000],[0.00000000,0.97094828,-0.23928945,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.451,186.984,-5.000],[0.00000000,0.97667206,-0.21473634,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.115,186.790,-5.000],[0.00000000,0.98160253,-0.19093578,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.167,186.590,-5.000],[0.00000000,0.98580278,-0.16790735,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.604,186.382,-5.000],[0.00000000,0.98932449,-0.14572939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[200.496,186.298,-5.000],[0.00000000,0.99053979,-0.13722582,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[201.016,186.275,-4.675],[0.00000000,0.99085992,-0.13489481,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[202.222,186.221,-3.920],[0.00000000,0.99291663,-0.11881316,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[203.428,186.168,-3.166],[0.00000000,0.99471062,-0.10271698,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[205.841,186.253,-1.657],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,0.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,5.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,6.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.490,186.347,15.000],[0.00000000,0.99656355,-0.08283173,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_522()
    MoveL [[197.918,121.785,6.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.918,121.785,5.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.918,121.785,0.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.843,124.316,-1.583],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.768,126.848,-3.166],[0.00000000,0.77461404,-0.63243426,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.843,129.379,-4.749],[0.00000000,0.77119436,-0.63659976,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.855,129.781,-5.000],[0.00000000,0.77212893,-0.63546590,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.965,133.526,-5.000],[0.00000000,0.78078581,-0.62479878,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.075,137.271,-5.000],[0.00000000,0.78935698,-0.61393449,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.186,141.016,-5.000],[0.00000000,0.79784567,-0.60286174,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.296,144.761,-5.000],[0.00000000,0.80625502,-0.59156812,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.448,149.397,-5.000],[0.00000000,0.81611852,-0.57788456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.600,154.033,-5.000],[0.00000000,0.82588233,-0.56384251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.752,158.669,-5.000],[0.00000000,0.83555145,-0.54941221,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.904,163.304,-5.000],[0.00000000,0.84513076,-0.53455964,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.076,168.098,-5.000],[0.00000000,0.85635818,-0.51638229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.248,172.891,-5.000],[0.00000000,0.86738969,-0.49762950,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.420,177.684,-5.000],[0.00000000,0.87822417,-0.47824921,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.593,182.478,-5.000],[0.00000000,0.88885976,-0.45817937,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[199.582,183.237,-5.000],[0.00000000,0.88935760,-0.45721227,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,0.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,5.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,6.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.467,191.236,15.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_523()
    MoveL [[193.819,120.183,6.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.819,120.183,5.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.819,120.183,0.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.625,126.725,-4.091],[0.00000000,0.78343165,-0.62147796,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.586,128.179,-5.000],[0.00000000,0.78666154,-0.61738450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.476,132.294,-5.000],[0.00000000,0.79572571,-0.60565716,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.365,136.408,-5.000],[0.00000000,0.80468428,-0.59370296,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.255,140.522,-5.000],[0.00000000,0.81354136,-0.58150706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.145,144.637,-5.000],[0.00000000,0.82230082,-0.56905303,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.045,149.274,-5.000],[0.00000000,0.83165351,-0.55529491,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.945,153.912,-5.000],[0.00000000,0.84090323,-0.54118551,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.845,158.549,-5.000],[0.00000000,0.85005442,-0.52669486,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.745,163.187,-5.000],[0.00000000,0.85911131,-0.51178878,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.665,167.984,-5.000],[0.00000000,0.86816867,-0.49626925,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.585,172.781,-5.000],[0.00000000,0.87713388,-0.48024594,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.505,177.578,-5.000],[0.00000000,0.88601043,-0.46366530,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.425,182.375,-5.000],[0.00000000,0.89480168,-0.44646384,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.377,185.693,-5.000],[0.00000000,0.89472527,-0.44661695,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,0.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,5.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,6.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.263,193.692,15.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_524()
    MoveL [[189.631,121.539,6.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.631,121.539,5.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.631,121.539,0.000],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.556,124.071,-1.583],[0.00000000,0.78386208,-0.62093497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.482,126.602,-3.166],[0.00000000,0.79207017,-0.61043004,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.272,129.126,-4.749],[0.00000000,0.80570544,-0.59231643,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[189.238,129.527,-5.000],[0.00000000,0.80655766,-0.59115543,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.927,133.273,-5.000],[0.00000000,0.81447119,-0.58020400,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.616,137.020,-5.000],[0.00000000,0.82229321,-0.56906403,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.304,140.766,-5.000],[0.00000000,0.83002649,-0.55772396,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.993,144.512,-5.000],[0.00000000,0.83767361,-0.54617115,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.641,149.152,-5.000],[0.00000000,0.84651960,-0.53235755,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.289,153.791,-5.000],[0.00000000,0.85525963,-0.51819973,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.937,158.430,-5.000],[0.00000000,0.86389756,-0.50366756,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.585,163.069,-5.000],[0.00000000,0.87243697,-0.48872665,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.329,166.778,-5.000],[0.00000000,0.87908804,-0.47665943,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.072,170.486,-5.000],[0.00000000,0.88567757,-0.46430082,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.816,174.195,-5.000],[0.00000000,0.89220661,-0.45162746,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.560,177.903,-5.000],[0.00000000,0.89867613,-0.43861283,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.257,182.272,-5.000],[0.00000000,0.90057045,-0.43471010,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[185.247,183.031,-5.000],[0.00000000,0.89953754,-0.43684347,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[185.195,186.651,-2.737],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,0.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,5.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,6.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.132,191.030,15.000],[0.00000000,0.89454094,-0.44698602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_525()
    MoveL [[195.730,196.493,6.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.730,196.493,5.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.730,196.493,0.000],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.223,196.136,-1.583],[0.00000000,0.99955131,-0.02995279,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.716,195.779,-3.166],[0.00000000,0.99870348,-0.05090540,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[189.452,195.706,-3.957],[0.00000000,0.99757608,-0.06958426,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[188.187,195.633,-4.749],[0.00000000,0.99609670,-0.08826871,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[187.786,195.610,-5.000],[0.00000000,0.99592156,-0.09022327,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[183.079,195.339,-5.000],[0.00000000,0.99355174,-0.11337961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.977,194.963,-5.000],[0.00000000,0.99138153,-0.13100632,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.874,194.586,-5.000],[0.00000000,0.98882482,-0.14908211,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.490,194.054,-5.000],[0.00000000,0.98566214,-0.16873101,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.105,193.521,-5.000],[0.00000000,0.98197153,-0.18902889,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.108,192.784,-5.000],[0.00000000,0.97714321,-0.21258209,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[191.300,191.675,-4.091],[0.00000000,0.99965713,-0.02618448,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[189.863,191.448,-5.000],[0.00000000,0.99942824,-0.03381109,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[186.887,190.979,-5.000],[0.00000000,0.99876226,-0.04973889,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.910,190.509,-5.000],[0.00000000,0.99782800,-0.06587329,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.941,189.773,-5.000],[0.00000000,0.99636045,-0.08524002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.972,189.037,-5.000],[0.00000000,0.99446506,-0.10506779,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.729,188.148,-5.000],[0.00000000,0.99199464,-0.12628001,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.485,187.259,-5.000],[0.00000000,0.98896407,-0.14815553,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.968,186.217,-5.000],[0.00000000,0.98499955,-0.17255693,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.450,185.175,-5.000],[0.00000000,0.98022065,-0.19790775,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.224,184.400,-5.000],[0.00000000,0.98035289,-0.19725163,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[189.047,186.820,-5.000],[0.00000000,0.99995565,0.00941746,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[184.742,185.679,-5.000],[0.00000000,0.99986239,-0.01658903,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.906,184.583,-5.000],[0.00000000,0.99928613,-0.03777883,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.070,183.488,-5.000],[0.00000000,0.99823148,-0.05944670,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.968,182.242,-5.000],[0.00000000,0.99660793,-0.08229599,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.866,180.997,-5.000],[0.00000000,0.99438456,-0.10582694,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.297,179.538,-5.000],[0.00000000,0.99128341,-0.13174671,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[143.090,191.288,-5.000],[0.00000000,0.89316417,0.44973076,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.347,196.101,-5.000],[0.00000000,0.88263973,0.47005012,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.591,200.299,-5.000],[0.00000000,0.87255727,0.48851184,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.834,204.496,-5.000],[0.00000000,0.86235341,0.50630683,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.077,208.298,-5.000],[0.00000000,0.85217166,0.52326233,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.319,212.100,-5.000],[0.00000000,0.84186448,0.53968898,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.560,215.505,-5.000],[0.00000000,0.83164265,0.55531117,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.801,218.911,-5.000],[0.00000000,0.82129133,0.57050903,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.048,222.006,-5.000],[0.00000000,0.81045711,0.58579798,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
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
    MoveL [[150.064,183.682,-5.000],[0.00000000,0.88856356,0.45875353,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.025,187.000,-5.000],[0.00000000,0.88854171,0.45879586,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.968,191.594,-5.000],[0.00000000,0.87731024,0.47992369,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.910,196.188,-5.000],[0.00000000,0.86593485,0.50015680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.851,200.386,-5.000],[0.00000000,0.85433596,0.51972114,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.793,204.585,-5.000],[0.00000000,0.84257668,0.53857640,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.733,208.387,-5.000],[0.00000000,0.83060071,0.55686845,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.673,212.190,-5.000],[0.00000000,0.81844903,0.57457913,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.611,215.596,-5.000],[0.00000000,0.80604129,0.59185930,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.550,219.003,-5.000],[0.00000000,0.79343985,0.60864867,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.503,221.287,-5.000],[0.00000000,0.78377885,0.62104003,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.455,223.571,-5.000],[0.00000000,0.77399965,0.63318603,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[149.425,225.025,-4.091],[0.00000000,0.76770798,0.64079985,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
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
    MoveL [[156.851,191.451,-5.000],[0.00000000,0.86173278,0.50736242,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.473,196.275,-5.000],[0.00000000,0.84824398,0.52960566,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.112,200.474,-5.000],[0.00000000,0.83504783,0.55017735,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.751,204.673,-5.000],[0.00000000,0.82165085,0.56999113,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.389,208.476,-5.000],[0.00000000,0.80777597,0.58948959,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.026,212.280,-5.000],[0.00000000,0.79367282,0.60834485,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.663,215.687,-5.000],[0.00000000,0.77893991,0.62709857,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.299,219.095,-5.000],[0.00000000,0.76394535,0.64528095,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.922,222.205,-5.000],[0.00000000,0.74827622,0.66338729,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[153.874,222.604,-4.749],[0.00000000,0.74624383,0.66567270,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[153.569,225.118,-3.166],[0.00000000,0.75148103,0.65975470,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.512,227.650,-1.583],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,0.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,5.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,6.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.455,230.182,15.000],[0.00000000,0.76743740,0.64112389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_531()
    MoveL [[137.761,233.217,6.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.761,233.217,5.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.761,233.217,0.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.301,235.019,-4.191],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[130.055,235.366,-5.000],[0.00000000,0.98626604,0.16516448,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.324,235.570,-5.000],[0.00000000,0.98748897,0.15768811,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[128.361,235.926,-5.000],[0.00000000,0.99027681,0.13911091,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[127.399,236.282,-5.000],[0.00000000,0.99270298,0.12058521,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[125.473,236.993,-5.000],[0.00000000,0.99308506,0.11739706,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.512,237.601,-5.000],[0.00000000,0.99313332,0.11698806,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.845,238.427,-5.000],[0.00000000,0.99407306,0.10871404,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.473,239.857,-5.000],[0.00000000,0.99541578,0.09564222,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.374,241.276,-5.000],[0.00000000,0.99681805,0.07971061,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.562,242.678,-5.000],[0.00000000,0.99808833,0.06180366,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.046,244.063,-5.000],[0.00000000,0.99909795,0.04246508,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.727,244.947,-5.000],[0.00000000,0.99960712,0.02802882,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[89.330,245.013,-4.749],[0.00000000,0.99963656,0.02695820,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[86.832,245.428,-3.166],[0.00000000,0.99946489,0.03270986,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.314,245.699,-1.583],[0.00000000,0.99889058,0.04709150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,0.000],[0.00000000,0.99889058,0.04709150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,5.000],[0.00000000,0.99889058,0.04709150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,6.000],[0.00000000,0.99889058,0.04709150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[81.796,245.970,15.000],[0.00000000,0.99889058,0.04709150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_532()
    MoveL [[142.152,239.434,6.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.152,239.434,5.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.152,239.434,0.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.446,241.583,-5.000],[0.00000000,0.98331094,0.18193295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.250,242.475,-5.000],[0.00000000,0.98299917,0.18361002,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.000,243.555,-5.000],[0.00000000,0.98620773,0.16551228,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.073,244.611,-5.000],[0.00000000,0.98867214,0.15009133,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.468,245.645,-5.000],[0.00000000,0.99123839,0.13208504,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.186,246.655,-5.000],[0.00000000,0.99366959,0.11234206,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.226,247.643,-5.000],[0.00000000,0.99581607,0.09138032,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.589,248.608,-5.000],[0.00000000,0.99758018,0.06952548,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.051,249.122,-5.000],[0.00000000,0.99821708,0.05968801,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.275,249.550,-2.625],[0.00000000,0.99866871,0.05158310,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,0.000],[0.00000000,0.99826307,0.05891391,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,5.000],[0.00000000,0.99826307,0.05891391,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,6.000],[0.00000000,0.99826307,0.05891391,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[83.090,249.900,15.000],[0.00000000,0.99826307,0.05891391,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_533()
    MoveL [[141.613,247.026,6.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.613,247.026,5.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.613,247.026,0.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.490,248.734,-5.000],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[135.080,248.849,-4.665],[0.00000000,0.98405082,0.17788756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[134.128,249.114,-3.887],[0.00000000,0.98078684,0.19508250,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[133.176,249.380,-3.110],[0.00000000,0.97722242,0.21221767,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[131.216,249.640,-1.555],[0.00000000,0.97262878,0.23236449,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,0.000],[0.00000000,0.97580034,0.21866342,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,5.000],[0.00000000,0.97580034,0.21866342,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,6.000],[0.00000000,0.97580034,0.21866342,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[129.257,249.900,15.000],[0.00000000,0.97580034,0.21866342,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_534()
    MoveL [[101.295,239.759,6.000],[0.00000000,0.99999578,-0.00290578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.295,239.759,5.000],[0.00000000,0.99999578,-0.00290578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.295,239.759,0.000],[0.00000000,0.99999578,-0.00290578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.109,237.062,-3.653],[0.00000000,0.99999612,0.00278474,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.221,236.024,-5.000],[0.00000000,0.99984221,0.01776369,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[94.078,235.946,-5.000],[0.00000000,0.99982151,0.01889289,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[91.960,234.664,-5.000],[0.00000000,0.99925450,0.03860636,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.756,233.216,-5.000],[0.00000000,0.99841812,0.05622512,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.468,231.601,-5.000],[0.00000000,0.99740293,0.07202355,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.099,229.820,-5.000],[0.00000000,0.99627448,0.08623901,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.649,227.872,-5.000],[0.00000000,0.99479315,0.10191464,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.149,224.879,-5.000],[0.00000000,0.99375371,0.11159551,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.512,223.478,-3.653],[0.00000000,0.99323496,0.11612197,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,0.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,5.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,6.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.152,219.585,15.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_535()
    MoveL [[98.576,244.985,6.000],[0.00000000,0.99999578,-0.00290578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.576,244.985,5.000],[0.00000000,0.99999578,-0.00290578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.576,244.985,0.000],[0.00000000,0.99999578,-0.00290578,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[93.391,242.288,-3.653],[0.00000000,0.99999617,0.00276762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.502,241.250,-5.000],[0.00000000,0.99986838,0.01622444,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[91.132,241.047,-5.000],[0.00000000,0.99982207,0.01886328,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[88.815,239.645,-5.000],[0.00000000,0.99925533,0.03858472,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.437,238.083,-5.000],[0.00000000,0.99841901,0.05620922,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.997,236.361,-5.000],[0.00000000,0.99740378,0.07201180,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.494,234.479,-5.000],[0.00000000,0.99627524,0.08623025,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.925,232.437,-5.000],[0.00000000,0.99479455,0.10190098,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.226,229.273,-5.000],[0.00000000,0.99373591,0.11175390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.588,227.872,-3.653],[0.00000000,0.99323612,0.11611207,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,0.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,5.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,6.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.228,223.979,15.000],[0.00000000,0.99260414,0.12139611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_536()
    MoveL [[24.261,249.900,6.000],[0.00000000,0.72404852,0.68974904,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.261,249.900,5.000],[0.00000000,0.72404852,0.68974904,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.261,249.900,0.000],[0.00000000,0.72404852,0.68974904,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.481,248.581,-0.957],[0.00000000,0.72137542,0.69254422,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[21.930,245.863,-2.913],[0.00000000,0.72397404,0.68982722,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.250,243.116,-4.926],[0.00000000,0.73409941,0.67904201,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[20.185,243.017,-5.000],[0.00000000,0.73443709,0.67867677,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[18.440,240.340,-5.000],[0.00000000,0.74346771,0.66877183,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.501,237.535,-5.000],[0.00000000,0.75413094,0.65672409,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.237,231.832,-5.000],[0.00000000,0.76748516,0.64106671,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.458,226.006,-5.000],[0.00000000,0.78090152,0.62465416,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.404,223.695,-5.000],[0.00000000,0.78299848,0.62202362,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.165,220.053,-1.954],[0.00000000,0.78628652,0.61786205,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,0.000],[0.00000000,0.78547906,0.61888823,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,5.000],[0.00000000,0.78547906,0.61888823,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,6.000],[0.00000000,0.78547906,0.61888823,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,217.706,15.000],[0.00000000,0.78547906,0.61888823,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_537()
    MoveL [[17.509,249.900,6.000],[0.00000000,0.73262059,0.68063725,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.509,249.900,5.000],[0.00000000,0.73262059,0.68063725,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.509,249.900,0.000],[0.00000000,0.73262059,0.68063725,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.860,248.862,-0.765],[0.00000000,0.73092198,0.68246104,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[15.270,246.263,-2.669],[0.00000000,0.73410345,0.67903765,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.550,243.624,-4.638],[0.00000000,0.74347109,0.66876807,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[13.221,243.148,-5.000],[0.00000000,0.74538208,0.66663750,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[11.699,240.945,-5.000],[0.00000000,0.75413724,0.65671685,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.603,235.468,-5.000],[0.00000000,0.76749320,0.64105709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.251,232.601,-5.000],[0.00000000,0.77299932,0.63440685,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.982,229.834,-2.763],[0.00000000,0.77826048,0.62794158,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,0.000],[0.00000000,0.78185589,0.62345920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,5.000],[0.00000000,0.78185589,0.62345920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,6.000],[0.00000000,0.78185589,0.62345920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,226.481,15.000],[0.00000000,0.78185589,0.62345920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_538()
    MoveL [[86.228,189.915,6.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.228,189.915,5.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.228,189.915,0.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.018,184.123,-3.653],[0.00000000,0.81653312,0.57729860,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.352,181.994,-5.000],[0.00000000,0.81409901,0.58072609,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.294,175.980,-5.000],[0.00000000,0.80714488,0.59035341,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.795,168.572,-5.000],[0.00000000,0.79466433,0.60704910,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.630,165.145,-5.000],[0.00000000,0.78428744,0.62039763,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.518,161.904,-5.000],[0.00000000,0.77482400,0.63217701,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.461,158.849,-5.000],[0.00000000,0.76424419,0.64492699,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.455,155.981,-5.000],[0.00000000,0.75237711,0.65873263,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.501,153.300,-5.000],[0.00000000,0.73902506,0.67367793,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.597,150.808,-5.000],[0.00000000,0.72396160,0.68984028,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.740,148.503,-5.000],[0.00000000,0.70926779,0.70493915,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[96.870,148.264,-5.000],[0.00000000,0.70674137,0.70747200,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[97.328,147.422,-4.400],[0.00000000,0.69775733,0.71633421,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[97.928,146.387,-3.653],[0.00000000,0.69041207,0.72341633,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,0.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,5.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,6.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.928,141.371,15.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_539()
    MoveL [[80.391,189.118,6.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.391,189.118,5.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.391,189.118,0.000],[0.00000000,0.81936976,0.57326538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.182,183.327,-3.653],[0.00000000,0.81652968,0.57730346,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.515,181.198,-5.000],[0.00000000,0.81416382,0.58063523,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.495,174.944,-5.000],[0.00000000,0.80713572,0.59036593,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.054,167.256,-5.000],[0.00000000,0.79465644,0.60705942,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.926,163.671,-5.000],[0.00000000,0.78428256,0.62040379,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.862,160.259,-5.000],[0.00000000,0.77481759,0.63218486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.862,157.017,-5.000],[0.00000000,0.76423574,0.64493699,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.927,153.947,-5.000],[0.00000000,0.75236595,0.65874538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.059,151.047,-5.000],[0.00000000,0.73901030,0.67369413,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.259,148.316,-5.000],[0.00000000,0.72394209,0.68986074,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.529,145.755,-5.000],[0.00000000,0.70925321,0.70495382,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[91.811,145.238,-5.000],[0.00000000,0.70438985,0.70981331,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[92.192,144.538,-4.502],[0.00000000,0.69775006,0.71634130,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[92.872,143.363,-3.653],[0.00000000,0.69040817,0.72342004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,0.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,5.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,6.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.873,138.347,15.000],[0.00000000,0.68788537,0.72581934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_540()
    MoveL [[94.171,143.463,6.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.171,143.463,5.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.171,143.463,0.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[93.173,149.222,-3.653],[0.00000000,0.80849859,0.58849811,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.799,151.344,-5.000],[0.00000000,0.80805459,0.58910762,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.955,156.129,-5.000],[0.00000000,0.80705187,0.59048055,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.792,162.466,-5.000],[0.00000000,0.80484267,0.59348822,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.686,168.231,-5.000],[0.00000000,0.80216926,0.59709670,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.637,173.425,-5.000],[0.00000000,0.79886864,0.60150552,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.645,178.044,-5.000],[0.00000000,0.79469173,0.60701323,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.197,179.985,-5.000],[0.00000000,0.79287430,0.60938522,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.712,182.085,-3.653],[0.00000000,0.79090088,0.61194428,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,0.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,5.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,6.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[85.343,187.768,15.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_541()
    MoveL [[99.975,144.469,6.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.975,144.469,5.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[99.975,144.469,0.000],[0.00000000,0.80894091,0.58788995,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[98.977,150.228,-3.653],[0.00000000,0.80849850,0.58849824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.603,152.350,-5.000],[0.00000000,0.80805677,0.58910463,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.752,157.171,-5.000],[0.00000000,0.80705161,0.59048090,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.582,163.551,-5.000],[0.00000000,0.80484223,0.59348883,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.466,169.368,-5.000],[0.00000000,0.80216846,0.59709779,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.404,174.625,-5.000],[0.00000000,0.79886708,0.60150759,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.395,179.323,-5.000],[0.00000000,0.79468846,0.60701750,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.923,181.365,-5.000],[0.00000000,0.79282343,0.60945140,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.438,183.465,-3.653],[0.00000000,0.79089864,0.61194718,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,0.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,5.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,6.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.069,189.147,15.000],[0.00000000,0.78945844,0.61380402,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_542()
    MoveL [[191.755,150.293,6.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.755,150.293,5.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.755,150.293,0.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.895,158.291,-5.000],[0.00000000,0.89559907,0.44486212,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.908,159.050,-5.000],[0.00000000,0.89563280,0.44479421,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[192.308,178.155,-5.000],[0.00000000,0.89682554,0.44238438,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.835,196.808,-5.000],[0.00000000,0.89846388,0.43904744,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.487,215.010,-5.000],[0.00000000,0.89972952,0.43644793,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[193.518,215.768,-5.000],[0.00000000,0.89976686,0.43637094,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,0.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,5.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,6.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.836,223.762,15.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_543()
    MoveL [[198.877,147.608,6.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.877,147.608,5.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.877,147.608,0.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.017,155.607,-5.000],[0.00000000,0.89551864,0.44502400,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.075,158.925,-5.000],[0.00000000,0.89563279,0.44479423,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.474,177.979,-5.000],[0.00000000,0.89682552,0.44238444,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.999,196.579,-5.000],[0.00000000,0.89846385,0.43904750,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.650,214.725,-5.000],[0.00000000,0.89972950,0.43644797,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.782,218.041,-5.000],[0.00000000,0.89985583,0.43618744,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,0.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,5.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,6.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.100,226.034,15.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_544()
    MoveL [[206.089,150.042,6.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.089,150.042,5.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.089,150.042,0.000],[0.00000000,0.89524322,0.44557780,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.229,158.041,-5.000],[0.00000000,0.89559905,0.44486217,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.242,158.800,-5.000],[0.00000000,0.89563277,0.44479426,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.641,177.803,-5.000],[0.00000000,0.89682549,0.44238449,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.164,196.350,-5.000],[0.00000000,0.89846382,0.43904757,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.813,214.440,-5.000],[0.00000000,0.89972948,0.43644800,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.843,215.198,-5.000],[0.00000000,0.89976683,0.43637100,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,0.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,5.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,6.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.161,223.192,15.000],[0.00000000,0.90016010,0.43555918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_545()
    MoveL [[208.289,231.288,6.000],[0.00000000,0.41478359,0.90992009,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.289,231.288,5.000],[0.00000000,0.41478359,0.90992009,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.289,231.288,0.000],[0.00000000,0.41478359,0.90992009,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.957,236.979,-3.653],[0.00000000,0.41894812,0.90801017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.505,239.086,-5.000],[0.00000000,0.42520001,0.90509941,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[206.206,240.474,-5.000],[0.00000000,0.42930872,0.90315781,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[205.919,242.020,-5.000],[0.00000000,0.43321634,0.90128997,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[205.427,244.657,-3.323],[0.00000000,0.43986579,0.89806352,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.616,249.540,-0.230],[0.00000000,0.43642153,0.89974232,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,0.000],[0.00000000,0.42858226,0.90350277,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,5.000],[0.00000000,0.42858226,0.90350277,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,6.000],[0.00000000,0.42858226,0.90350277,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.543,249.900,15.000],[0.00000000,0.42858226,0.90350277,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_546()
    MoveL [[214.025,232.630,6.000],[0.00000000,0.41478359,0.90992009,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.025,232.630,5.000],[0.00000000,0.41478359,0.90992009,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.025,232.630,0.000],[0.00000000,0.41478359,0.90992009,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.693,238.321,-3.653],[0.00000000,0.41896994,0.90800010,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.241,240.428,-5.000],[0.00000000,0.42558915,0.90491650,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[211.984,241.624,-5.000],[0.00000000,0.42933751,0.90314412,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[211.909,242.023,-5.000],[0.00000000,0.43029321,0.90268918,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[211.229,245.675,-2.679],[0.00000000,0.43901662,0.89847894,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,0.000],[0.00000000,0.44251905,0.89675910,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,5.000],[0.00000000,0.44251905,0.89675910,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,6.000],[0.00000000,0.44251905,0.89675910,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.511,249.900,15.000],[0.00000000,0.44251905,0.89675910,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_547()
    MoveL [[189.157,233.463,6.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.157,233.463,5.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.157,233.463,0.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.577,229.063,-2.763],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.917,225.499,-5.000],[0.00000000,0.39874646,0.91706121,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[189.989,224.744,-5.000],[0.00000000,0.39625138,0.91814206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[190.669,220.459,-5.000],[0.00000000,0.40012909,0.91645879,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.349,216.174,-5.000],[0.00000000,0.41454869,0.91002713,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.033,212.219,-5.000],[0.00000000,0.42818296,0.90369207,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.716,208.265,-5.000],[0.00000000,0.44136899,0.89732570,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.404,204.641,-5.000],[0.00000000,0.45352429,0.89124392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.092,201.016,-5.000],[0.00000000,0.46532717,0.88513876,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.476,194.429,-5.000],[0.00000000,0.48640324,0.87373445,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.869,188.502,-5.000],[0.00000000,0.50435954,0.86349375,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.516,186.071,-5.000],[0.00000000,0.51220651,0.85886232,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.620,185.683,-4.749],[0.00000000,0.51344790,0.85812077,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.945,184.459,-3.957],[0.00000000,0.52866413,0.84883110,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[198.271,183.235,-3.166],[0.00000000,0.54369037,0.83928588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[198.723,180.743,-1.583],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,0.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,5.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,6.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.175,178.251,15.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_548()
    MoveL [[196.050,236.692,6.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.050,236.692,5.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.050,236.692,0.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.810,228.728,-5.000],[0.00000000,0.40981688,0.91216781,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.125,225.425,-5.000],[0.00000000,0.40954422,0.91229027,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.551,221.144,-5.000],[0.00000000,0.42600232,0.90472207,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.977,216.863,-5.000],[0.00000000,0.44186264,0.89708272,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.407,212.913,-5.000],[0.00000000,0.45643949,0.88975445,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.837,208.963,-5.000],[0.00000000,0.47054925,0.88237373,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.271,205.343,-5.000],[0.00000000,0.48382366,0.87516551,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.704,201.724,-5.000],[0.00000000,0.49672425,0.86790841,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.142,198.435,-5.000],[0.00000000,0.50875076,0.86091385,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.579,195.146,-5.000],[0.00000000,0.52047814,0.85387499,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.461,189.230,-5.000],[0.00000000,0.54173366,0.84055020,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.107,185.409,-5.000],[0.00000000,0.55725081,0.83034423,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[202.350,183.975,-4.091],[0.00000000,0.56296889,0.82647809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,0.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,5.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,6.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.518,177.535,15.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_549()
    MoveL [[203.429,234.825,6.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.429,234.825,5.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.429,234.825,0.000],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.854,230.367,-2.799],[0.00000000,0.41047410,0.91187226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.189,226.862,-5.000],[0.00000000,0.42072751,0.90718706,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.261,226.106,-5.000],[0.00000000,0.42293067,0.90616204,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.347,223.968,-5.000],[0.00000000,0.43809852,0.89892697,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.433,221.829,-5.000],[0.00000000,0.45302090,0.89149990,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.606,217.553,-5.000],[0.00000000,0.46917171,0.88310696,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.782,213.607,-5.000],[0.00000000,0.48469484,0.87468332,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.958,209.661,-5.000],[0.00000000,0.49972754,0.86618265,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.137,206.046,-5.000],[0.00000000,0.51413208,0.85771103,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.317,202.431,-5.000],[0.00000000,0.52813532,0.84916022,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.499,199.147,-5.000],[0.00000000,0.54153744,0.84067663,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.682,195.864,-5.000],[0.00000000,0.55460778,0.83211190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.867,192.911,-5.000],[0.00000000,0.56706712,0.82367158,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.052,189.958,-5.000],[0.00000000,0.57925173,0.81514872,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.219,187.642,-5.000],[0.00000000,0.58970833,0.80761630,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[206.247,187.241,-4.749],[0.00000000,0.59150071,0.80630448,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[206.429,184.715,-3.166],[0.00000000,0.58263968,0.81273058,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[206.655,183.469,-2.374],[0.00000000,0.57164088,0.82050393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[206.881,182.223,-1.583],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,0.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,5.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,6.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.333,179.731,15.000],[0.00000000,0.56053839,0.82812844,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_550()
    MoveL [[204.510,210.296,6.000],[0.00000000,0.53034813,0.84777996,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.510,210.296,5.000],[0.00000000,0.53034813,0.84777996,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.510,210.296,0.000],[0.00000000,0.53034813,0.84777996,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.319,204.454,-3.653],[0.00000000,0.53063503,0.84760042,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.245,202.300,-5.000],[0.00000000,0.53084333,0.84746997,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.994,194.931,-5.000],[0.00000000,0.53155584,0.84702325,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.664,186.032,-5.000],[0.00000000,0.53291862,0.84616650,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.329,177.758,-5.000],[0.00000000,0.53449477,0.84517178,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.988,170.109,-5.000],[0.00000000,0.53633869,0.84400285,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.642,163.082,-5.000],[0.00000000,0.53852500,0.84260953,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.409,158.831,-5.000],[0.00000000,0.53976988,0.84181262,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.290,156.679,-3.653],[0.00000000,0.54039943,0.84140862,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,0.000],[0.00000000,0.54108453,0.84096821,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,5.000],[0.00000000,0.54108453,0.84096821,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,6.000],[0.00000000,0.54108453,0.84096821,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[201.951,150.844,15.000],[0.00000000,0.54108453,0.84096821,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_551()
    MoveL [[198.622,210.488,6.000],[0.00000000,0.86467046,0.50233952,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.622,210.488,5.000],[0.00000000,0.86467046,0.50233952,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.622,210.488,0.000],[0.00000000,0.86467046,0.50233952,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.431,204.646,-3.653],[0.00000000,0.86484042,0.50204686,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.358,202.493,-5.000],[0.00000000,0.86496399,0.50183393,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.107,195.140,-5.000],[0.00000000,0.86538549,0.50110673,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.778,186.260,-5.000],[0.00000000,0.86619099,0.49971308,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.444,178.008,-5.000],[0.00000000,0.86712083,0.49809785,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.104,170.384,-5.000],[0.00000000,0.86820618,0.49620362,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.759,163.388,-5.000],[0.00000000,0.86948962,0.49395121,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.528,159.173,-5.000],[0.00000000,0.87021671,0.49266914,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.410,157.021,-3.653],[0.00000000,0.87058713,0.49201428,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,0.000],[0.00000000,0.87098767,0.49130488,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,5.000],[0.00000000,0.87098767,0.49130488,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,6.000],[0.00000000,0.87098767,0.49130488,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.070,151.186,15.000],[0.00000000,0.87098767,0.49130488,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_552()
    MoveL [[249.900,115.799,6.000],[0.00000000,0.96231935,0.27192180,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,115.799,5.000],[0.00000000,0.96231935,0.27192180,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,115.799,0.000],[0.00000000,0.96231935,0.27192180,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.917,115.277,-5.000],[0.00000000,0.96175246,0.27392007,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[240.317,115.172,-5.000],[0.00000000,0.96163831,0.27432055,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[229.737,114.374,-5.000],[0.00000000,0.96030657,0.27894674,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.583,113.598,-5.000],[0.00000000,0.95954098,0.28156901,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.436,113.416,-3.653],[0.00000000,0.95936036,0.28218380,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,0.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,5.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,6.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.614,112.898,15.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_553()
    MoveL [[249.900,121.700,6.000],[0.00000000,0.95170668,0.30700878,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,121.700,5.000],[0.00000000,0.95170668,0.30700878,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,121.700,0.000],[0.00000000,0.95170668,0.30700878,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.864,121.695,-0.023],[0.00000000,0.95170668,0.30700878,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[249.827,121.690,-0.046],[0.00000000,0.95722256,0.28935267,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[249.791,121.688,-0.069],[0.00000000,0.96241091,0.27159756,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[241.917,121.178,-5.000],[0.00000000,0.96183304,0.27363698,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.904,121.048,-5.000],[0.00000000,0.96168457,0.27415832,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.266,120.246,-5.000],[0.00000000,0.96030668,0.27894637,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.061,119.466,-5.000],[0.00000000,0.95954023,0.28157158,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.914,119.284,-3.653],[0.00000000,0.95936041,0.28218365,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,0.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,5.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,6.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.092,118.766,15.000],[0.00000000,0.95906297,0.28319289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_554()
    MoveL [[132.229,0.100,6.000],[0.00000000,0.97068268,0.24036458,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.229,0.100,5.000],[0.00000000,0.97068268,0.24036458,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.229,0.100,0.000],[0.00000000,0.97068268,0.24036458,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.97068268,0.24036458,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.96416029,0.26532043,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.95699641,0.29009975,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.94919581,0.31468607,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.94076367,0.33906300,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.93170560,0.36321435,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.92202764,0.38712404,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.91173623,0.41077616,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.90083820,0.43415498,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.88934081,0.45724494,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,0.000],[0.00000000,0.87725170,0.48003067,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.86457894,0.50249703,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.85133093,0.52462905,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.83751651,0.54641202,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.82314485,0.56783144,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.80822553,0.58887307,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.79276847,0.60952289,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.77678395,0.62976718,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.76028260,0.64959246,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.74327541,0.66898555,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.72577370,0.68793353,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.70778910,0.70642380,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.68933358,0.72444407,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.67041943,0.74198234,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.65105922,0.75902694,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.63126583,0.77556653,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.61105245,0.79159011,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.59043251,0.80708702,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.56941973,0.82204694,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.54802809,0.83645993,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.230,0.100,-0.001],[0.00000000,0.52627184,0.85031638,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[132.415,8.097,-5.000],[0.00000000,0.52776361,0.84939130,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.486,11.172,-5.000],[0.00000000,0.52833692,0.84903480,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.786,20.307,-5.000],[0.00000000,0.53082845,0.84747929,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.857,22.461,-3.653],[0.00000000,0.53141525,0.84711147,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,0.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,5.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,6.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.077,28.302,15.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_555()
    MoveL [[138.121,0.100,6.000],[0.00000000,0.52632004,0.85028655,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.121,0.100,5.000],[0.00000000,0.52632004,0.85028655,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.121,0.100,0.000],[0.00000000,0.52632004,0.85028655,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.307,8.098,-5.000],[0.00000000,0.52781684,0.84935822,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.374,11.008,-5.000],[0.00000000,0.52836103,0.84901980,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.673,20.085,-5.000],[0.00000000,0.53083012,0.84747825,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.743,22.239,-3.653],[0.00000000,0.53141529,0.84711144,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,0.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,5.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,6.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.963,28.080,15.000],[0.00000000,0.53243084,0.84647351,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_556()
    MoveL [[138.661,30.048,6.000],[0.00000000,0.76929360,0.63889542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.661,30.048,5.000],[0.00000000,0.76929360,0.63889542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.661,30.048,0.000],[0.00000000,0.76929360,0.63889542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.292,34.629,-3.653],[0.00000000,0.76603891,0.64279421,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[142.705,35.173,-4.080],[0.00000000,0.75647014,0.65402824,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[143.115,35.759,-4.527],[0.00000000,0.74405717,0.66811595,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[143.522,36.386,-4.994],[0.00000000,0.73215302,0.68114019,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.526,36.394,-5.000],[0.00000000,0.73202058,0.68128252,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[143.924,37.056,-5.000],[0.00000000,0.72076467,0.69317984,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[144.321,37.768,-5.000],[0.00000000,0.70989066,0.70431189,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[144.712,38.523,-5.000],[0.00000000,0.69952300,0.71461009,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[145.097,39.320,-5.000],[0.00000000,0.68964880,0.72414400,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[145.475,40.159,-5.000],[0.00000000,0.67805473,0.73501142,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[146.209,41.963,-5.000],[0.00000000,0.66298732,0.74863062,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[146.911,43.935,-5.000],[0.00000000,0.64719782,0.76232210,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.579,46.073,-5.000],[0.00000000,0.63291086,0.77422467,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.211,48.375,-5.000],[0.00000000,0.61996530,0.78462923,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.805,50.842,-5.000],[0.00000000,0.60821201,0.79377462,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[148.915,51.363,-5.000],[0.00000000,0.60659010,0.79501475,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[149.361,53.471,-3.653],[0.00000000,0.59999978,0.80000016,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,0.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,5.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,6.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.494,59.205,15.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_557()
    MoveL [[143.278,26.390,6.000],[0.00000000,0.76929360,0.63889542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.278,26.390,5.000],[0.00000000,0.76929360,0.63889542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.278,26.390,0.000],[0.00000000,0.76929360,0.63889542,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[146.908,30.971,-3.653],[0.00000000,0.76605352,0.64277679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[147.464,31.702,-4.227],[0.00000000,0.75649795,0.65399607,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[148.001,32.468,-4.812],[0.00000000,0.74408181,0.66808852,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[148.165,32.721,-5.000],[0.00000000,0.74036077,0.67220974,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[148.521,33.270,-5.000],[0.00000000,0.73217463,0.68111696,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[149.023,34.107,-5.000],[0.00000000,0.72078349,0.69316027,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[149.509,34.980,-5.000],[0.00000000,0.70990696,0.70429546,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.980,35.887,-5.000],[0.00000000,0.69953705,0.71459633,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[150.435,36.829,-5.000],[0.00000000,0.68966088,0.72413249,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_52, tBrush \WObj:=wCanvas;
    MoveL [[150.876,37.807,-5.000],[0.00000000,0.67807793,0.73499002,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[151.714,39.868,-5.000],[0.00000000,0.66301809,0.74860337,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.499,42.071,-5.000],[0.00000000,0.64722040,0.76230292,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.232,44.417,-5.000],[0.00000000,0.63292749,0.77421108,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.916,46.908,-5.000],[0.00000000,0.61997761,0.78461951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.551,49.545,-5.000],[0.00000000,0.60822119,0.79376759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[154.694,50.220,-5.000],[0.00000000,0.60623387,0.79528643,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[155.139,52.329,-3.653],[0.00000000,0.60000372,0.79999721,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,0.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,5.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,6.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.273,58.063,15.000],[0.00000000,0.59739093,0.80195017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_558()
    MoveL [[171.075,57.882,6.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.075,57.882,5.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[171.075,57.882,0.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.592,52.607,-3.653],[0.00000000,0.31979294,0.94748745,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.383,50.851,-4.857],[0.00000000,0.33438943,0.94243499,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[174.469,50.638,-5.000],[0.00000000,0.33637863,0.94172683,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[175.152,48.944,-5.000],[0.00000000,0.35220912,0.93592133,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[175.897,46.889,-5.000],[0.00000000,0.36810891,0.92978268,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.615,44.685,-5.000],[0.00000000,0.38234654,0.92401901,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.307,42.334,-5.000],[0.00000000,0.39514285,0.91861969,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.970,39.836,-5.000],[0.00000000,0.40924398,0.91242499,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.211,34.403,-5.000],[0.00000000,0.42634159,0.90456224,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.332,28.390,-5.000],[0.00000000,0.44297953,0.89653173,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.008,23.932,-5.000],[0.00000000,0.45036582,0.89284412,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.332,21.802,-3.653],[0.00000000,0.45388541,0.89106006,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,0.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,5.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,6.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.122,16.010,15.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_559()
    MoveL [[176.391,60.419,6.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[176.391,60.419,5.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[176.391,60.419,0.000],[0.00000000,0.31462955,0.94921454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[178.908,55.143,-3.653],[0.00000000,0.31977590,0.94749321,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.794,53.179,-5.000],[0.00000000,0.33422346,0.94249386,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[179.802,53.160,-5.000],[0.00000000,0.33435995,0.94244545,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[180.655,51.047,-5.000],[0.00000000,0.35218744,0.93592949,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.467,48.803,-5.000],[0.00000000,0.36809289,0.92978902,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.242,46.428,-5.000],[0.00000000,0.38233462,0.92402394,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.980,43.920,-5.000],[0.00000000,0.39513391,0.91862353,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.682,41.278,-5.000],[0.00000000,0.40922989,0.91243131,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.980,35.594,-5.000],[0.00000000,0.42632529,0.90456993,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.141,29.368,-5.000],[0.00000000,0.44296970,0.89653659,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.845,24.729,-5.000],[0.00000000,0.45045477,0.89279925,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.168,22.598,-3.653],[0.00000000,0.45388167,0.89106197,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,0.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,5.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,6.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.958,16.807,15.000],[0.00000000,0.45721940,0.88935393,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_560()
    MoveL [[183.599,6.855,6.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.599,6.855,5.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.599,6.855,0.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.207,10.712,-3.653],[0.00000000,0.57226973,0.82006546,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.624,12.174,-5.000],[0.00000000,0.57611080,0.81737161,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.357,16.114,-5.000],[0.00000000,0.58639965,0.81002188,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.274,22.251,-5.000],[0.00000000,0.60280289,0.79789014,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.954,29.124,-5.000],[0.00000000,0.61655962,0.78730822,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.799,35.102,-5.000],[0.00000000,0.62369577,0.78166718,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.392,36.734,-3.653],[0.00000000,0.62563505,0.78011588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,0.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,5.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,6.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.639,41.215,15.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_561()
    MoveL [[187.486,11.282,6.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.486,11.282,5.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.486,11.282,0.000],[0.00000000,0.56710191,0.82364764,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.093,15.138,-3.653],[0.00000000,0.57227767,0.82005992,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.510,16.600,-5.000],[0.00000000,0.57626187,0.81726511,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.452,20.348,-5.000],[0.00000000,0.58641228,0.81001274,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.538,26.315,-5.000],[0.00000000,0.60281057,0.79788434,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.355,33.039,-5.000],[0.00000000,0.61656443,0.78730446,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.315,38.884,-5.000],[0.00000000,0.62366387,0.78169264,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.908,40.516,-3.653],[0.00000000,0.62563691,0.78011438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,0.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,5.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,6.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.155,44.997,15.000],[0.00000000,0.62842255,0.77787216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_562()
    MoveL [[154.804,43.994,6.000],[0.00000000,0.50816679,0.86125868,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.804,43.994,5.000],[0.00000000,0.50816679,0.86125868,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.804,43.994,0.000],[0.00000000,0.50816679,0.86125868,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[159.691,40.788,-3.653],[0.00000000,0.50720697,0.86182428,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.498,39.614,-5.000],[0.00000000,0.50639208,0.86230334,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.663,36.258,-5.000],[0.00000000,0.50406020,0.86366852,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.088,32.175,-5.000],[0.00000000,0.49923781,0.86646501,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.965,28.541,-5.000],[0.00000000,0.49337002,0.86981954,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.290,25.356,-5.000],[0.00000000,0.48607824,0.87391530,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.191,23.693,-5.000],[0.00000000,0.48212286,0.87610362,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.061,22.622,-3.653],[0.00000000,0.47956858,0.87750440,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,0.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,5.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,6.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.164,19.772,15.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_563()
    MoveL [[151.572,39.069,6.000],[0.00000000,0.50816679,0.86125868,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.572,39.069,5.000],[0.00000000,0.50816679,0.86125868,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.572,39.069,0.000],[0.00000000,0.50816679,0.86125868,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.459,35.862,-3.653],[0.00000000,0.50720669,0.86182444,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.266,34.688,-5.000],[0.00000000,0.50639703,0.86230044,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.478,31.302,-5.000],[0.00000000,0.50405946,0.86366895,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.958,27.185,-5.000],[0.00000000,0.49923652,0.86646575,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.902,23.509,-5.000],[0.00000000,0.49336763,0.86982089,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.311,20.274,-5.000],[0.00000000,0.48607350,0.87391793,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.319,18.550,-5.000],[0.00000000,0.48206297,0.87613657,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.189,17.478,-3.653],[0.00000000,0.47956539,0.87750614,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,0.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,5.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,6.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.292,14.629,15.000],[0.00000000,0.47712030,0.87883799,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_564()
    MoveL [[249.900,16.210,6.000],[0.00000000,0.47959850,0.87748805,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.210,5.000],[0.00000000,0.47959850,0.87748805,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,16.210,0.000],[0.00000000,0.47959850,0.87748805,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.405,22.025,-3.647],[0.00000000,0.47675318,0.87903720,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.194,24.179,-5.000],[0.00000000,0.47639447,0.87923166,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.646,29.759,-5.000],[0.00000000,0.47546483,0.87973473,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.873,38.251,-5.000],[0.00000000,0.47833230,0.87817892,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.086,47.499,-5.000],[0.00000000,0.48074790,0.87685886,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.458,55.355,-5.000],[0.00000000,0.48200689,0.87616743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.286,57.503,-3.653],[0.00000000,0.48235096,0.87597805,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,0.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,5.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,6.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.834,63.331,15.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_565()
    MoveL [[244.140,15.611,6.000],[0.00000000,0.47210144,0.88154423,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.140,15.611,5.000],[0.00000000,0.47210144,0.88154423,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[244.140,15.611,0.000],[0.00000000,0.47210144,0.88154423,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.545,21.425,-3.653],[0.00000000,0.47300216,0.88106127,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.334,23.570,-5.000],[0.00000000,0.47368129,0.88069633,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.781,29.205,-5.000],[0.00000000,0.47546445,0.87973494,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.005,37.735,-5.000],[0.00000000,0.47833208,0.87817904,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.215,47.015,-5.000],[0.00000000,0.48074776,0.87685893,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.585,54.899,-5.000],[0.00000000,0.48200776,0.87616695,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.414,57.047,-3.653],[0.00000000,0.48235091,0.87597808,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,0.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,5.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,6.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.961,62.874,15.000],[0.00000000,0.48284498,0.87570584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_566()
    MoveL [[245.500,57.706,6.000],[0.00000000,0.60122970,0.79907625,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.500,57.706,5.000],[0.00000000,0.60122970,0.79907625,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.500,57.706,0.000],[0.00000000,0.60122970,0.79907625,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[241.447,61.917,-3.653],[0.00000000,0.59662067,0.80252338,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.918,63.435,-5.000],[0.00000000,0.59228438,0.80572900,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.998,66.333,-5.000],[0.00000000,0.58396002,0.81178242,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.931,70.976,-5.000],[0.00000000,0.56912127,0.82225360,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.244,75.854,-5.000],[0.00000000,0.55659673,0.83078281,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.934,80.970,-5.000],[0.00000000,0.54590622,0.83784629,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.706,85.008,-5.000],[0.00000000,0.54051233,0.84133609,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.001,86.325,-3.653],[0.00000000,0.53874788,0.84246704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,0.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,5.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,6.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.338,89.849,15.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_567()
    MoveL [[241.256,53.621,6.000],[0.00000000,0.60122970,0.79907625,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.256,53.621,5.000],[0.00000000,0.60122970,0.79907625,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[241.256,53.621,0.000],[0.00000000,0.60122970,0.79907625,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[237.203,57.833,-3.653],[0.00000000,0.59661128,0.80253036,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.673,59.351,-5.000],[0.00000000,0.59208621,0.80587463,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.937,62.066,-5.000],[0.00000000,0.58394514,0.81179312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.026,66.566,-5.000],[0.00000000,0.56911260,0.82225960,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.474,71.328,-5.000],[0.00000000,0.55659150,0.83078632,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.281,76.349,-5.000],[0.00000000,0.54590295,0.83784842,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.155,80.308,-5.000],[0.00000000,0.54053683,0.84132035,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.449,81.625,-3.653],[0.00000000,0.53874661,0.84246786,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,0.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,5.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,6.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.786,85.149,15.000],[0.00000000,0.53653196,0.84388000,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_568()
    MoveL [[193.944,89.566,6.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.944,89.566,5.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.944,89.566,0.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[198.584,86.012,-3.653],[0.00000000,0.53616129,0.84411556,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[199.395,85.410,-4.284],[0.00000000,0.52704563,0.84983699,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[200.242,84.817,-4.931],[0.00000000,0.51263675,0.85860559,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[200.335,84.757,-5.000],[0.00000000,0.51167955,0.85917637,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[202.046,83.657,-5.000],[0.00000000,0.49400579,0.86945861,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.995,82.529,-5.000],[0.00000000,0.47458775,0.88020820,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.091,81.431,-5.000],[0.00000000,0.45713430,0.88939768,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.335,80.360,-5.000],[0.00000000,0.44141720,0.89730199,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.726,79.314,-5.000],[0.00000000,0.42722930,0.90414331,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.267,78.292,-5.000],[0.00000000,0.41438646,0.91010102,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.958,77.292,-5.000],[0.00000000,0.40015016,0.91644959,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.793,75.358,-5.000],[0.00000000,0.38273891,0.92385655,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.165,74.101,-5.000],[0.00000000,0.37367480,0.92755978,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.236,73.505,-3.653],[0.00000000,0.36936814,0.92928315,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,0.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,5.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,6.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[233.881,71.989,15.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_569()
    MoveL [[197.526,94.243,6.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.526,94.243,5.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.526,94.243,0.000],[0.00000000,0.53927784,0.84212791,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[202.166,90.688,-3.653],[0.00000000,0.53615230,0.84412127,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[202.839,90.188,-4.177],[0.00000000,0.52702889,0.84984737,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[203.554,89.688,-4.723],[0.00000000,0.51260464,0.85862476,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[203.928,89.448,-5.000],[0.00000000,0.50815225,0.86126726,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[205.110,88.688,-5.000],[0.00000000,0.49396340,0.86948270,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[206.834,87.691,-5.000],[0.00000000,0.47455680,0.88022488,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.725,86.700,-5.000],[0.00000000,0.45711166,0.88940932,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.782,85.718,-5.000],[0.00000000,0.44140055,0.89731018,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.004,84.747,-5.000],[0.00000000,0.42721697,0.90414914,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.390,83.786,-5.000],[0.00000000,0.41437726,0.91010520,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.941,82.839,-5.000],[0.00000000,0.40013581,0.91645585,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.529,80.987,-5.000],[0.00000000,0.38272230,0.92386343,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.693,79.790,-5.000],[0.00000000,0.37380850,0.92750590,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.764,79.195,-3.653],[0.00000000,0.36936196,0.92928561,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,0.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,5.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,6.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.409,77.678,15.000],[0.00000000,0.36528720,0.93089487,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_570()
    MoveL [[236.672,114.797,6.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.672,114.797,5.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.672,114.797,0.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[230.874,114.054,-3.653],[0.00000000,0.17597756,0.98439418,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.739,113.762,-5.000],[0.00000000,0.17368411,0.98480142,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.531,113.186,-5.000],[0.00000000,0.16916072,0.98558848,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.777,112.286,-5.000],[0.00000000,0.15864301,0.98733601,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.617,111.355,-5.000],[0.00000000,0.14572174,0.98932562,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.054,110.395,-5.000],[0.00000000,0.12949468,0.99158012,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.097,109.409,-5.000],[0.00000000,0.11183637,0.99372664,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[203.814,109.042,-5.000],[0.00000000,0.10052733,0.99493430,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[203.348,108.909,-4.697],[0.00000000,0.09641448,0.99534127,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[201.756,108.406,-3.653],[0.00000000,0.08572863,0.99631852,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,0.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,5.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,6.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.210,106.558,15.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_571()
    MoveL [[235.923,120.640,6.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.923,120.640,5.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.923,120.640,0.000],[0.00000000,0.17804746,0.98402190,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[230.126,119.896,-3.653],[0.00000000,0.17597602,0.98439445,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.990,119.604,-5.000],[0.00000000,0.17371826,0.98479539,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.679,119.015,-5.000],[0.00000000,0.16915651,0.98558920,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.802,118.096,-5.000],[0.00000000,0.15863546,0.98733722,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.491,117.137,-5.000],[0.00000000,0.14570737,0.98932773,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.742,116.137,-5.000],[0.00000000,0.12946527,0.99158396,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.547,115.092,-5.000],[0.00000000,0.11180730,0.99372991,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[201.951,114.636,-5.000],[0.00000000,0.09881950,0.99510537,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[201.653,114.550,-4.806],[0.00000000,0.09639115,0.99534353,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[199.894,113.994,-3.653],[0.00000000,0.08571444,0.99631975,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,0.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,5.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,6.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.349,112.147,15.000],[0.00000000,0.08188340,0.99664192,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_572()
    MoveL [[187.980,165.838,6.000],[0.00000000,0.46090970,0.88744704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.980,165.838,5.000],[0.00000000,0.46090970,0.88744704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.980,165.838,0.000],[0.00000000,0.46090970,0.88744704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.184,163.177,-3.653],[0.00000000,0.45521281,0.89038267,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.128,162.246,-5.000],[0.00000000,0.45059525,0.89272836,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.064,159.881,-5.000],[0.00000000,0.43881282,0.89857850,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.423,156.776,-5.000],[0.00000000,0.41826057,0.90832708,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.263,153.861,-5.000],[0.00000000,0.39941373,0.91677079,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.537,151.806,-5.000],[0.00000000,0.38943292,0.92105483,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.584,151.135,-3.653],[0.00000000,0.38616483,0.92242979,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,0.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,5.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,6.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.171,149.417,15.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_573()
    MoveL [[190.661,171.083,6.000],[0.00000000,0.46090970,0.88744704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.661,171.083,5.000],[0.00000000,0.46090970,0.88744704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.661,171.083,0.000],[0.00000000,0.46090970,0.88744704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.866,168.423,-3.653],[0.00000000,0.45520746,0.89038540,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.809,167.491,-5.000],[0.00000000,0.45040268,0.89282553,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.479,165.253,-5.000],[0.00000000,0.43880320,0.89858319,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.592,162.253,-5.000],[0.00000000,0.41825299,0.90833058,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.204,159.423,-5.000],[0.00000000,0.39940778,0.91677338,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.268,157.436,-5.000],[0.00000000,0.38951395,0.92102057,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.316,156.765,-3.653],[0.00000000,0.38616222,0.92243089,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,0.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,5.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,6.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.903,155.047,15.000],[0.00000000,0.38193887,0.92418759,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_574()
    MoveL [[225.905,163.548,6.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.905,163.548,5.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.905,163.548,0.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.083,164.059,-3.653],[0.00000000,0.28513136,0.95848845,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.938,164.270,-5.000],[0.00000000,0.28747756,0.95778737,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.526,164.802,-5.000],[0.00000000,0.29339100,0.95599253,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.654,165.645,-5.000],[0.00000000,0.30602214,0.95202439,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.473,166.586,-5.000],[0.00000000,0.32133663,0.94696503,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.986,167.622,-5.000],[0.00000000,0.34023991,0.94033867,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.299,168.254,-5.000],[0.00000000,0.34964498,0.93688227,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.201,168.748,-3.653],[0.00000000,0.35696378,0.93411823,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,0.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,5.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,6.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.550,170.239,15.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_575()
    MoveL [[225.390,157.680,6.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.390,157.680,5.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.390,157.680,0.000],[0.00000000,0.28261133,0.95923451,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.567,158.191,-3.653],[0.00000000,0.28513327,0.95848788,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.423,158.402,-5.000],[0.00000000,0.28744107,0.95779833,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.882,158.947,-5.000],[0.00000000,0.29339617,0.95599094,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.857,159.809,-5.000],[0.00000000,0.30603119,0.95202149,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.488,160.778,-5.000],[0.00000000,0.32135327,0.94695938,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.772,161.858,-5.000],[0.00000000,0.34027236,0.94032692,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.796,162.558,-5.000],[0.00000000,0.35008825,0.93671672,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.699,163.052,-3.653],[0.00000000,0.35698529,0.93411001,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,0.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,5.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,6.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.047,164.543,15.000],[0.00000000,0.36321559,0.93170512,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_576()
    MoveL [[157.737,189.883,6.000],[0.00000000,0.16234053,0.98673479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.737,189.883,5.000],[0.00000000,0.16234053,0.98673479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[157.737,189.883,0.000],[0.00000000,0.16234053,0.98673479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.713,194.123,-3.653],[0.00000000,0.16779834,0.98582134,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.265,195.718,-5.000],[0.00000000,0.17706384,0.98419937,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[151.214,196.876,-5.000],[0.00000000,0.18377903,0.98296758,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[148.784,199.795,-5.000],[0.00000000,0.20428248,0.97891198,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.424,202.878,-5.000],[0.00000000,0.22372685,0.97465189,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.132,206.124,-5.000],[0.00000000,0.24212746,0.97024445,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.909,209.534,-5.000],[0.00000000,0.25951092,0.96574017,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.754,213.107,-5.000],[0.00000000,0.27591232,0.96118281,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.666,216.843,-5.000],[0.00000000,0.29137273,0.95660960,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.644,220.741,-5.000],[0.00000000,0.30593715,0.95205171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.690,224.802,-5.000],[0.00000000,0.31965277,0.94753475,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.801,229.026,-5.000],[0.00000000,0.33556819,0.94201592,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.219,237.961,-5.000],[0.00000000,0.35595323,0.93450377,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.704,242.333,-5.000],[0.00000000,0.36203885,0.93216301,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.897,247.547,-1.552],[0.00000000,0.36927405,0.92932054,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,0.000],[0.00000000,0.37149716,0.92843409,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,5.000],[0.00000000,0.37149716,0.92843409,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,6.000],[0.00000000,0.37149716,0.92843409,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[124.106,249.900,15.000],[0.00000000,0.37149716,0.92843409,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_577()
    MoveL [[162.010,193.937,6.000],[0.00000000,0.16234053,0.98673479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.010,193.937,5.000],[0.00000000,0.16234053,0.98673479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.010,193.937,0.000],[0.00000000,0.16234053,0.98673479,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[157.987,198.177,-3.653],[0.00000000,0.16780272,0.98582060,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.538,199.773,-5.000],[0.00000000,0.17776070,0.98407374,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[155.660,200.740,-5.000],[0.00000000,0.18378752,0.98296600,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[153.388,203.470,-5.000],[0.00000000,0.20429037,0.97891034,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.170,206.366,-5.000],[0.00000000,0.22373405,0.97465023,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.007,209.431,-5.000],[0.00000000,0.24213396,0.97024283,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.900,212.664,-5.000],[0.00000000,0.25951672,0.96573862,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.848,216.065,-5.000],[0.00000000,0.27591744,0.96118134,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.853,219.635,-5.000],[0.00000000,0.29137722,0.95660823,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.914,223.374,-5.000],[0.00000000,0.30594107,0.95205045,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.033,227.281,-5.000],[0.00000000,0.31965618,0.94753360,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.210,231.358,-5.000],[0.00000000,0.33557488,0.94201354,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.739,240.018,-5.000],[0.00000000,0.35596210,0.93450039,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.932,242.347,-5.000],[0.00000000,0.35695642,0.93412104,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.503,249.353,-0.366],[0.00000000,0.35994501,0.93297352,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,0.000],[0.00000000,0.35281264,0.93569399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,5.000],[0.00000000,0.35281264,0.93569399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,6.000],[0.00000000,0.35281264,0.93569399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.295,249.900,15.000],[0.00000000,0.35281264,0.93569399,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_578()
    MoveL [[142.821,172.817,6.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.821,172.817,5.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[142.821,172.817,0.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.730,165.048,-5.000],[0.00000000,0.33804388,0.94113035,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[144.911,164.311,-5.000],[0.00000000,0.33757632,0.94129816,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.042,156.426,-5.000],[0.00000000,0.32330465,0.94629494,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.185,152.749,-5.000],[0.00000000,0.30792278,0.95141135,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.378,149.250,-5.000],[0.00000000,0.29443435,0.95567171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.621,145.929,-5.000],[0.00000000,0.27988399,0.96003383,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.910,142.787,-5.000],[0.00000000,0.26417581,0.96447454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.245,139.825,-5.000],[0.00000000,0.24720910,0.96896216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.623,137.041,-5.000],[0.00000000,0.22888015,0.97345461,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.041,134.438,-5.000],[0.00000000,0.20908517,0.97789743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.498,132.013,-5.000],[0.00000000,0.18772451,0.98222172,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.989,129.765,-5.000],[0.00000000,0.16470837,0.98634231,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.513,127.694,-5.000],[0.00000000,0.14645699,0.98921704,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.979,127.095,-5.000],[0.00000000,0.14591019,0.98929784,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,0.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,5.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,6.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.883,120.774,15.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_579()
    MoveL [[135.249,173.591,6.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.249,173.591,5.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.249,173.591,0.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.158,165.822,-5.000],[0.00000000,0.33915231,0.94073148,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.950,162.600,-5.000],[0.00000000,0.33756836,0.94130102,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.170,154.386,-5.000],[0.00000000,0.32329398,0.94629858,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.369,150.529,-5.000],[0.00000000,0.30791683,0.95141328,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.628,146.838,-5.000],[0.00000000,0.29442708,0.95567395,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.947,143.314,-5.000],[0.00000000,0.27987510,0.96003642,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.325,139.955,-5.000],[0.00000000,0.26416497,0.96447751,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.763,136.764,-5.000],[0.00000000,0.24719590,0.96896552,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.261,133.738,-5.000],[0.00000000,0.22886416,0.97345837,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.819,130.879,-5.000],[0.00000000,0.20906593,0.97790155,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.436,128.186,-5.000],[0.00000000,0.18770158,0.98222610,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[153.113,125.660,-5.000],[0.00000000,0.16468141,0.98634681,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.850,123.300,-5.000],[0.00000000,0.14644245,0.98921919,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.884,120.678,-5.000],[0.00000000,0.14459648,0.98949071,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,0.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,5.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,6.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.788,114.358,15.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_580()
    MoveL [[128.899,169.395,6.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.899,169.395,5.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[128.899,169.395,0.000],[0.00000000,0.34296707,0.93934743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.808,161.627,-5.000],[0.00000000,0.33802991,0.94113537,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.989,160.889,-5.000],[0.00000000,0.33756102,0.94130365,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.298,152.347,-5.000],[0.00000000,0.32328416,0.94630193,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.553,148.309,-5.000],[0.00000000,0.30791144,0.95141502,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.878,144.426,-5.000],[0.00000000,0.29442057,0.95567595,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.273,140.698,-5.000],[0.00000000,0.27986725,0.96003871,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.740,137.124,-5.000],[0.00000000,0.26415552,0.96448010,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.282,133.702,-5.000],[0.00000000,0.24718458,0.96896841,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.900,130.435,-5.000],[0.00000000,0.22885068,0.97346154,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.596,127.320,-5.000],[0.00000000,0.20905002,0.97790495,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.375,124.360,-5.000],[0.00000000,0.18768302,0.98222965,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.237,121.555,-5.000],[0.00000000,0.16466009,0.98635037,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.187,118.906,-5.000],[0.00000000,0.14643109,0.98922087,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[149.652,118.306,-5.000],[0.00000000,0.14588653,0.98930133,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,0.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,5.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,6.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.556,111.986,15.000],[0.00000000,0.14014400,0.99013113,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_581()
    MoveL [[165.869,102.556,6.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.869,102.556,5.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[165.869,102.556,0.000],[0.00000000,0.24558072,-0.96937614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[161.987,99.302,-3.166],[0.00000000,0.23428864,-0.97216708,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.653,97.523,-5.000],[0.00000000,0.22136011,-0.97519214,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.158,94.099,-5.000],[0.00000000,0.19623924,-0.98055605,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.984,91.657,-5.000],[0.00000000,0.18335495,-0.98304677,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.811,89.215,-5.000],[0.00000000,0.17031687,-0.98538935,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.877,86.931,-5.000],[0.00000000,0.15733732,-0.98754492,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.943,84.647,-5.000],[0.00000000,0.14417504,-0.98955220,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.248,82.520,-5.000],[0.00000000,0.13110903,-0.99136795,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.552,80.393,-5.000],[0.00000000,0.11782525,-0.99303434,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.093,78.421,-5.000],[0.00000000,0.10470070,-0.99450378,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.634,76.448,-5.000],[0.00000000,0.09131485,-0.99582207,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.409,74.626,-5.000],[0.00000000,0.07819542,-0.99693805,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[164.650,96.125,-4.091],[0.00000000,0.24649999,-0.96914279,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[163.539,95.186,-5.000],[0.00000000,0.24231658,-0.97019723,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[158.126,90.614,-5.000],[0.00000000,0.22172975,-0.97510816,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.093,85.431,-5.000],[0.00000000,0.19785055,-0.98023220,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.551,80.575,-5.000],[0.00000000,0.17404586,-0.98473755,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.501,76.047,-5.000],[0.00000000,0.15039224,-0.98862641,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.943,71.845,-5.000],[0.00000000,0.12701755,-0.99190047,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.876,67.972,-5.000],[0.00000000,0.10413234,-0.99456345,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.300,64.425,-5.000],[0.00000000,0.07871564,-0.99689711,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.972,62.060,-5.000],[0.00000000,0.07959037,-0.99682765,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[165.170,90.943,-5.000],[0.00000000,0.26267582,-0.96488414,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[161.093,87.130,-5.000],[0.00000000,0.24731125,-0.96893609,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.375,81.647,-5.000],[0.00000000,0.22558662,-0.97422311,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.160,76.503,-5.000],[0.00000000,0.20429494,-0.97890938,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.450,71.700,-5.000],[0.00000000,0.18362174,-0.98299698,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.251,67.243,-5.000],[0.00000000,0.16385644,-0.98648419,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[138.937,64.646,6.000],[0.00000000,0.54343734,0.83944974,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.937,64.646,5.000],[0.00000000,0.54343734,0.83944974,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.937,64.646,0.000],[0.00000000,0.54343734,0.83944974,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.564,58.812,-3.653],[0.00000000,0.54405722,0.83904812,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.421,56.662,-5.000],[0.00000000,0.54481394,0.83855696,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.165,52.840,-5.000],[0.00000000,0.54615808,0.83768213,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.775,47.554,-5.000],[0.00000000,0.54956061,0.83545385,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.392,42.953,-5.000],[0.00000000,0.55407714,0.83246533,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.017,39.032,-5.000],[0.00000000,0.56036672,0.82824462,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[136.891,37.923,-5.000],[0.00000000,0.56247977,0.82681105,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[136.647,35.782,-3.653],[0.00000000,0.56654986,0.82402746,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,0.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,5.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,6.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.916,29.983,15.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_585()
    MoveL [[133.058,65.021,6.000],[0.00000000,0.54343734,0.83944974,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.058,65.021,5.000],[0.00000000,0.54343734,0.83944974,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.058,65.021,0.000],[0.00000000,0.54343734,0.83944974,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.686,59.188,-3.653],[0.00000000,0.54405699,0.83904827,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.542,57.037,-5.000],[0.00000000,0.54481822,0.83855418,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.289,53.252,-5.000],[0.00000000,0.54615736,0.83768260,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.902,48.013,-5.000],[0.00000000,0.54955897,0.83545493,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.525,43.475,-5.000],[0.00000000,0.55407296,0.83246811,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.158,39.640,-5.000],[0.00000000,0.56035389,0.82825329,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[131.046,38.659,-5.000],[0.00000000,0.56230050,0.82693298,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[130.803,36.518,-3.653],[0.00000000,0.56654011,0.82403416,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,0.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,5.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,6.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.072,30.719,15.000],[0.00000000,0.56904048,0.82230951,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_586()
    MoveL [[146.867,54.786,6.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.867,54.786,5.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.867,54.786,0.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[141.140,53.614,-3.653],[0.00000000,0.13923977,0.99025870,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.033,53.164,-5.000],[0.00000000,0.13766196,0.99047927,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.027,51.668,-5.000],[0.00000000,0.13241406,0.99119449,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.591,49.699,-5.000],[0.00000000,0.12223293,0.99250144,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.834,47.706,-5.000],[0.00000000,0.11033805,0.99389412,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.758,45.692,-5.000],[0.00000000,0.09627681,0.99535460,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.421,44.313,-5.000],[0.00000000,0.08811793,0.99611005,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.367,43.659,-3.653],[0.00000000,0.08425304,0.99644439,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,0.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,5.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,6.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[96.829,41.790,15.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_587()
    MoveL [[145.686,60.557,6.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.686,60.557,5.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.686,60.557,0.000],[0.00000000,0.14135590,0.98995884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[139.960,59.386,-3.653],[0.00000000,0.13923893,0.99025882,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.852,58.936,-5.000],[0.00000000,0.13767830,0.99047700,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.744,57.418,-5.000],[0.00000000,0.13241192,0.99119478,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.190,55.421,-5.000],[0.00000000,0.12222959,0.99250185,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.297,53.393,-5.000],[0.00000000,0.11033267,0.99389471,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.063,51.334,-5.000],[0.00000000,0.09626784,0.99535547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.536,49.894,-5.000],[0.00000000,0.08800042,0.99612044,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.483,49.241,-3.653],[0.00000000,0.08424740,0.99644487,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,0.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,5.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,6.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[94.945,47.371,15.000],[0.00000000,0.07986797,0.99680545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_588()
    MoveL [[108.553,82.044,6.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.553,82.044,5.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[108.553,82.044,0.000],[0.00000000,0.16385317,0.98648474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[104.543,86.296,-3.653],[0.00000000,0.16712235,0.98593616,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[103.620,87.300,-4.505],[0.00000000,0.17698534,0.98421349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[103.101,87.897,-5.000],[0.00000000,0.18473419,0.98278852,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[102.732,88.321,-5.000],[0.00000000,0.19023273,0.98173902,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[101.877,89.359,-5.000],[0.00000000,0.20359714,0.97905475,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[101.056,90.414,-5.000],[0.00000000,0.21705738,0.97615885,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[100.269,91.485,-5.000],[0.00000000,0.23059112,0.97305074,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[99.514,92.573,-5.000],[0.00000000,0.24417514,0.96973115,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[98.793,93.679,-5.000],[0.00000000,0.25778549,0.96620217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[98.105,94.802,-5.000],[0.00000000,0.27139774,0.96246728,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[97.450,95.942,-5.000],[0.00000000,0.28498722,0.95853132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[96.828,97.100,-5.000],[0.00000000,0.29852928,0.95440048,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[96.238,98.275,-5.000],[0.00000000,0.31199954,0.95008225,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[95.681,99.469,-5.000],[0.00000000,0.32537416,0.94558535,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[95.157,100.681,-5.000],[0.00000000,0.33863003,0.94091961,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[94.665,101.911,-5.000],[0.00000000,0.35174505,0.93609584,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[94.488,102.392,-5.000],[0.00000000,0.35674540,0.93420165,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[94.206,103.159,-4.489],[0.00000000,0.36469831,0.93112574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[93.779,104.427,-3.653],[0.00000000,0.37430650,0.92730504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,0.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,5.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,6.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.989,109.991,15.000],[0.00000000,0.37748540,0.92601553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
