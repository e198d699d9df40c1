MODULE Bristle_P005
  ! bristle painting program Bristle: module 6 of 8: part 5, strokes 406..517; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part005()
    ! stroke 406: source stroke 75, grey10
    IF nLastStroke < 406 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-22.5469,22.4745,36.4409,0.0000,31.0846,167.7769],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_406;
      nLastStroke := 406;
    ENDIF
    ! stroke 407: source stroke 88, grey10
    IF nLastStroke < 407 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[1.084,178.207,15.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.0607,26.6066,30.2022,0.0000,33.1912,135.7110],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_407;
      nLastStroke := 407;
    ENDIF
    ! stroke 408: source stroke 88, grey10
    IF nLastStroke < 408 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[2.542,185.677,15.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.2855,25.4050,32.0425,0.0000,32.5525,135.4862],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_408;
      nLastStroke := 408;
    ENDIF
    ! stroke 409: source stroke 88, grey10
    IF nLastStroke < 409 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-20.6451,24.3412,33.6543,0.0000,32.0045,136.1266],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_409;
      nLastStroke := 409;
    ENDIF
    ! stroke 410: source stroke 123, grey10
    IF nLastStroke < 410 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[76.032,132.829,15.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.5965,30.7272,23.7434,0.0000,35.5294,131.4420],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_410;
      nLastStroke := 410;
    ENDIF
    ! stroke 411: source stroke 123, grey10
    IF nLastStroke < 411 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[75.145,140.388,15.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.8929,29.5361,25.6328,0.0000,34.8311,131.1456],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_411;
      nLastStroke := 411;
    ENDIF
    ! stroke 412: source stroke 123, grey10
    IF nLastStroke < 412 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[79.247,146.800,15.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.3810,28.4249,27.3793,0.0000,34.1958,131.6575],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_412;
      nLastStroke := 412;
    ENDIF
    ! stroke 413: source stroke 140, grey10
    IF nLastStroke < 413 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[2.4923,43.5315,2.4982,0.0000,43.9704,143.1561],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_413;
      nLastStroke := 413;
    ENDIF
    ! stroke 414: source stroke 140, grey10
    IF nLastStroke < 414 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[146.682,59.834,15.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.8201,42.5749,4.1354,0.0000,43.2897,143.4839],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_414;
      nLastStroke := 414;
    ENDIF
    ! stroke 415: source stroke 127, grey10
    IF nLastStroke < 415 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[178.084,67.211,15.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.9927,41.7449,5.5503,0.0000,42.7048,75.4347],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_415;
      nLastStroke := 415;
    ENDIF
    ! stroke 416: source stroke 127, grey10
    IF nLastStroke < 416 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[185.509,65.535,15.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[7.9287,42.2107,4.7569,0.0000,43.0324,76.3707],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_416;
      nLastStroke := 416;
    ENDIF
    ! stroke 417: source stroke 127, grey10
    IF nLastStroke < 417 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[8.4193,43.3950,2.7322,0.0000,43.8728,76.8613],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_417;
      nLastStroke := 417;
    ENDIF
    ! stroke 418: source stroke 133, grey10
    IF nLastStroke < 418 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[151.208,10.740,15.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.0662,52.0454,-12.3433,0.0000,50.2979,76.0329],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_418;
      nLastStroke := 418;
    ENDIF
    ! stroke 419: source stroke 133, grey10
    IF nLastStroke < 419 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[147.054,14.916,15.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.6031,51.1353,-10.7361,0.0000,49.6008,75.5697],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_419;
      nLastStroke := 419;
    ENDIF
    ! stroke 420: source stroke 134, grey10
    IF nLastStroke < 420 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[184.578,83.705,15.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.1445,39.0456,10.1134,0.0000,40.8410,144.7622],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_420;
      nLastStroke := 420;
    ENDIF
    ! stroke 421: source stroke 134, grey10
    IF nLastStroke < 421 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[8.1267,37.7475,12.2856,0.0000,39.9669,144.7444],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_421;
      nLastStroke := 421;
    ENDIF
    ! stroke 422: source stroke 134, grey10
    IF nLastStroke < 422 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[187.200,97.799,15.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.7911,36.7442,13.9539,0.0000,39.3019,145.4088],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_422;
      nLastStroke := 422;
    ENDIF
    ! stroke 423: source stroke 136, grey50
    IF nLastStroke < 423 THEN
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
      MoveAbsJ [[15.2832,48.7723,-6.5848,0.0000,47.8125,178.0391],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_423;
      nLastStroke := 423;
    ENDIF
    ! stroke 424: source stroke 136, grey50
    IF nLastStroke < 424 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,50.970,15.000],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.5442,47.2645,-3.9531,0.0000,46.6886,178.0540],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_424;
      nLastStroke := 424;
    ENDIF
    ! stroke 425: source stroke 152, grey50
    IF nLastStroke < 425 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[112.413,103.784,15.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.8196,34.9810,16.8621,0.0000,38.1568,174.1334],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_425;
      nLastStroke := 425;
    ENDIF
    ! stroke 426: source stroke 152, grey50
    IF nLastStroke < 426 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[117.416,106.894,15.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.1052,34.4456,17.7392,0.0000,37.8153,174.8477],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_426;
      nLastStroke := 426;
    ENDIF
    ! stroke 427: source stroke 128, grey50
    IF nLastStroke < 427 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[0.7918,46.6744,-2.9271,0.0000,46.2527,125.5985],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_427;
      nLastStroke := 427;
    ENDIF
    ! stroke 428: source stroke 128, grey50
    IF nLastStroke < 428 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[134.115,29.951,15.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.1110,48.0479,-5.3187,0.0000,47.2708,125.9178],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_428;
      nLastStroke := 428;
    ENDIF
    ! stroke 429: source stroke 128, grey50
    IF nLastStroke < 429 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[131.716,22.728,15.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.8062,49.4609,-7.7912,0.0000,48.3303,125.6130],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_429;
      nLastStroke := 429;
    ENDIF
    ! stroke 430: source stroke 219, grey50
    IF nLastStroke < 430 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-7.6105,51.4559,-11.3017,0.0000,49.8459,183.0994],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_430;
      nLastStroke := 430;
    ENDIF
    ! stroke 431: source stroke 219, grey50
    IF nLastStroke < 431 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[54.854,15.422,15.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.2367,51.9755,-12.2197,0.0000,50.2442,182.4732],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_431;
      nLastStroke := 431;
    ENDIF
    ! stroke 432: source stroke 197, grey50
    IF nLastStroke < 432 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[19.252,56.774,15.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-13.4192,45.3008,-0.5476,0.0000,45.2468,180.6267],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_432;
      nLastStroke := 432;
    ENDIF
    ! stroke 433: source stroke 197, grey50
    IF nLastStroke < 433 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[13.531,55.372,15.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.0741,45.8083,-1.4253,0.0000,45.6170,179.9718],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_433;
      nLastStroke := 433;
    ENDIF
    ! stroke 434: source stroke 221, grey50
    IF nLastStroke < 434 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,95.542,15.000],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.1611,39.5218,9.3128,0.0000,41.1653,154.3959],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_434;
      nLastStroke := 434;
    ENDIF
    ! stroke 435: source stroke 221, grey50
    IF nLastStroke < 435 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,105.195,15.000],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.5552,37.9450,11.9561,0.0000,40.0989,154.0232],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_435;
      nLastStroke := 435;
    ENDIF
    ! stroke 436: source stroke 149, grey50
    IF nLastStroke < 436 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-10.0826,38.0871,11.7188,0.0000,40.1941,172.2183],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_436;
      nLastStroke := 436;
    ENDIF
    ! stroke 437: source stroke 149, grey50
    IF nLastStroke < 437 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[57.676,94.019,15.000],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.4157,37.5102,12.6810,0.0000,39.8088,172.8852],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_437;
      nLastStroke := 437;
    ENDIF
    ! stroke 438: source stroke 89, grey50
    IF nLastStroke < 438 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[46.760,117.613,15.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.5637,33.9723,18.5118,0.0000,37.5159,189.5618],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_438;
      nLastStroke := 438;
    ENDIF
    ! stroke 439: source stroke 89, grey50
    IF nLastStroke < 439 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[54.345,116.990,15.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.4519,33.8346,18.7362,0.0000,37.4292,190.6735],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_439;
      nLastStroke := 439;
    ENDIF
    ! stroke 440: source stroke 89, grey50
    IF nLastStroke < 440 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-21.8474,23.0350,35.6099,0.0000,31.3551,180.9278],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[67.419,106.428,15.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.3235,35.2045,16.4953,0.0000,38.3002,163.7793],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_449;
      nLastStroke := 449;
    ENDIF
    ! stroke 450: source stroke 103, grey50
    IF nLastStroke < 450 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-8.7491,35.7454,15.6052,0.0000,38.6494,163.3536],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_450;
      nLastStroke := 450;
    ENDIF
    ! stroke 451: source stroke 103, grey50
    IF nLastStroke < 451 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[59.601,103.669,15.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.3700,35.8582,15.4191,0.0000,38.7227,162.7327],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_451;
      nLastStroke := 451;
    ENDIF
    ! stroke 452: source stroke 105, grey50
    IF nLastStroke < 452 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[43.409,131.729,15.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.4922,31.8275,21.9830,0.0000,36.1895,190.8810],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_452;
      nLastStroke := 452;
    ENDIF
    ! stroke 453: source stroke 105, grey50
    IF nLastStroke < 453 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[50.964,130.809,15.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.3394,31.7202,22.1554,0.0000,36.1245,192.0338],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_453;
      nLastStroke := 453;
    ENDIF
    ! stroke 454: source stroke 105, grey50
    IF nLastStroke < 454 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[57.394,134.882,15.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.4902,30.8733,23.5105,0.0000,35.6162,192.8830],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_454;
      nLastStroke := 454;
    ENDIF
    ! stroke 455: source stroke 108, grey50
    IF nLastStroke < 455 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-12.7480,27.6979,28.5133,0.0000,33.7888,234.8850],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_455;
      nLastStroke := 455;
    ENDIF
    ! stroke 456: source stroke 108, grey50
    IF nLastStroke < 456 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[48.493,152.774,15.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.4259,28.3290,27.5293,0.0000,34.1417,235.2071],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_456;
      nLastStroke := 456;
    ENDIF
    ! stroke 457: source stroke 108, grey50
    IF nLastStroke < 457 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[52.033,150.159,15.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.7814,28.6209,27.0725,0.0000,34.3067,235.8516],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_457;
      nLastStroke := 457;
    ENDIF
    ! stroke 458: source stroke 99, grey70
    IF nLastStroke < 458 THEN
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
      MoveAbsJ [[5.5046,21.6959,37.5869,0.0000,30.7172,198.7348],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_464;
      nLastStroke := 464;
    ENDIF
    ! stroke 465: source stroke 96, grey70
    IF nLastStroke < 465 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[162.745,187.620,15.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.8896,21.7601,37.4928,0.0000,30.7471,200.1198],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_465;
      nLastStroke := 465;
    ENDIF
    ! stroke 466: source stroke 96, grey70
    IF nLastStroke < 466 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[168.357,192.762,15.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.0324,21.0543,38.5238,0.0000,30.4220,201.2626],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[0.6582,12.6643,50.0855,0.0000,27.2502,122.4058],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-11.7267,20.9087,38.7353,0.0000,30.3560,-53.5309],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_477;
      nLastStroke := 477;
    ENDIF
    ! stroke 478: source stroke 158, grey70
    IF nLastStroke < 478 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[64.172,202.596,15.000],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.5594,19.9648,40.0986,0.0000,29.9366,-53.3636],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_478;
      nLastStroke := 478;
    ENDIF
    ! stroke 479: source stroke 148, grey70
    IF nLastStroke < 479 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[82.740,178.161,15.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.4805,23.3618,35.1232,0.0000,31.5151,0.9904],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_479;
      nLastStroke := 479;
    ENDIF
    ! stroke 480: source stroke 148, grey70
    IF nLastStroke < 480 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[77.182,176.209,15.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.4008,23.7955,34.4744,0.0000,31.7300,0.0702],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_480;
      nLastStroke := 480;
    ENDIF
    ! stroke 481: source stroke 169, grey70
    IF nLastStroke < 481 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[56.529,225.154,15.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-13.9892,16.6339,44.7825,0.0000,28.5836,24.1843],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_481;
      nLastStroke := 481;
    ENDIF
    ! stroke 482: source stroke 169, grey70
    IF nLastStroke < 482 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[62.323,224.095,15.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.7986,16.5822,44.8536,0.0000,28.5642,25.3749],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-21.4576,26.0619,31.0390,0.0000,32.8991,-28.4823],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_483;
      nLastStroke := 483;
    ENDIF
    ! stroke 484: source stroke 135, grey10
    IF nLastStroke < 484 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,193.525,15.000],[0.00000000,0.72413953,0.68965350,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-22.1727,24.3808,33.5947,0.0000,32.0246,-19.3781],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_484;
      nLastStroke := 484;
    ENDIF
    ! stroke 485: source stroke 135, grey10
    IF nLastStroke < 485 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[1.114,204.788,15.000],[0.00000000,0.72193536,0.69196050,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-22.7655,22.6463,36.1867,0.0000,31.1670,-20.3365],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_485;
      nLastStroke := 485;
    ENDIF
    ! stroke 486: source stroke 145, grey10
    IF nLastStroke < 486 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[71.574,164.382,15.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.0449,25.8074,31.4286,0.0000,32.7641,-61.3221],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_486;
      nLastStroke := 486;
    ENDIF
    ! stroke 487: source stroke 145, grey10
    IF nLastStroke < 487 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[70.560,158.579,15.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.0596,26.7520,29.9781,0.0000,33.2699,-61.3368],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_487;
      nLastStroke := 487;
    ENDIF
    ! stroke 488: source stroke 142, grey10
    IF nLastStroke < 488 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[10.7229,38.3967,11.2012,0.0000,40.4021,0.4431],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_488;
      nLastStroke := 488;
    ENDIF
    ! stroke 489: source stroke 142, grey10
    IF nLastStroke < 489 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[205.634,97.486,15.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.3279,37.3387,12.9664,0.0000,39.6948,1.0481],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_489;
      nLastStroke := 489;
    ENDIF
    ! stroke 490: source stroke 142, grey10
    IF nLastStroke < 490 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[212.433,100.907,15.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.3572,37.0093,13.5140,0.0000,39.4767,2.0773],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_490;
      nLastStroke := 490;
    ENDIF
    ! stroke 491: source stroke 157, grey50
    IF nLastStroke < 491 THEN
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
      MoveAbsJ [[12.9709,42.5398,4.1952,0.0000,43.2649,-54.0787],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_491;
      nLastStroke := 491;
    ENDIF
    ! stroke 492: source stroke 157, grey50
    IF nLastStroke < 492 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[223.374,76.606,15.000],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.0804,41.5046,5.9590,0.0000,42.5365,-53.9692],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_492;
      nLastStroke := 492;
    ENDIF
    ! stroke 493: source stroke 109, grey50
    IF nLastStroke < 493 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[210.298,115.959,15.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.5225,34.4820,17.6796,0.0000,37.8384,-96.2812],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_493;
      nLastStroke := 493;
    ENDIF
    ! stroke 494: source stroke 109, grey50
    IF nLastStroke < 494 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[214.689,109.742,15.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.9430,35.6484,15.7650,0.0000,38.5866,-95.8607],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[13.8922,36.2623,14.7517,0.0000,38.9859,-94.9115],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_495;
      nLastStroke := 495;
    ENDIF
    ! stroke 496: source stroke 111, grey50
    IF nLastStroke < 496 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,143.153,15.000],[0.00000000,0.08724492,-0.99618689,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[19.2905,31.9696,21.7547,0.0000,36.2758,-80.7197],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_496;
      nLastStroke := 496;
    ENDIF
    ! stroke 497: source stroke 111, grey50
    IF nLastStroke < 497 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,153.843,15.000],[0.00000000,0.11542972,-0.99331565,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[19.8404,30.3354,24.3669,0.0000,35.2977,-83.4164],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_497;
      nLastStroke := 497;
    ENDIF
    ! stroke 498: source stroke 111, grey50
    IF nLastStroke < 498 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[246.076,160.236,15.000],[0.00000000,0.10967546,-0.99396745,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[19.6137,29.1558,26.2322,0.0000,34.6119,-82.9795],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_498;
      nLastStroke := 498;
    ENDIF
    ! stroke 499: source stroke 190, grey50
    IF nLastStroke < 499 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[204.503,109.818,15.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.5169,35.2770,16.3762,0.0000,38.3469,-117.9769],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_499;
      nLastStroke := 499;
    ENDIF
    ! stroke 500: source stroke 190, grey50
    IF nLastStroke < 500 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[209.938,107.546,15.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.2120,35.8331,15.4605,0.0000,38.7064,-117.2818],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[11.2799,23.6644,34.6709,0.0000,31.6647,-156.6905],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_501;
      nLastStroke := 501;
    ENDIF
    ! stroke 502: source stroke 104, grey50
    IF nLastStroke < 502 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[192.994,178.305,15.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[11.9344,24.0363,34.1132,0.0000,31.8506,-156.0360],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_502;
      nLastStroke := 502;
    ENDIF
    ! stroke 503: source stroke 104, grey50
    IF nLastStroke < 503 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[197.151,179.749,15.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.6966,23.9521,34.2395,0.0000,31.8083,-155.2738],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_503;
      nLastStroke := 503;
    ENDIF
    ! stroke 504: source stroke 245, grey50
    IF nLastStroke < 504 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[105.283,200.615,15.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.7679,19.3911,40.9197,0.0000,29.6892,-60.0040],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_504;
      nLastStroke := 504;
    ENDIF
    ! stroke 505: source stroke 245, grey50
    IF nLastStroke < 505 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[105.894,206.474,15.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-3.7242,18.4296,42.2825,0.0000,29.2878,-59.9603],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_505;
      nLastStroke := 505;
    ENDIF
    ! stroke 506: source stroke 175, grey50
    IF nLastStroke < 506 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-20.0116,26.9183,29.7215,0.0000,33.3602,4.0814],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_506;
      nLastStroke := 506;
    ENDIF
    ! stroke 507: source stroke 175, grey50
    IF nLastStroke < 507 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[12.210,174.549,15.000],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.1146,26.5447,30.2975,0.0000,33.1578,4.9785],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_507;
      nLastStroke := 507;
    ENDIF
    ! stroke 508: source stroke 137, grey50
    IF nLastStroke < 508 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[46.851,132.221,15.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.9963,31.6306,22.2992,0.0000,36.0703,-63.5159],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_508;
      nLastStroke := 508;
    ENDIF
    ! stroke 509: source stroke 137, grey50
    IF nLastStroke < 509 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[49.708,139.276,15.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.7897,30.4158,24.2391,0.0000,35.3451,-63.3093],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_509;
      nLastStroke := 509;
    ENDIF
    ! stroke 510: source stroke 137, grey50
    IF nLastStroke < 510 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[47.452,146.545,15.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.3747,29.3444,25.9353,0.0000,34.7204,-63.8943],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-68.0035,35.9513,9.5994,0.0000,44.4493,-38.7955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      MoveAbsJ [[-19.5942,31.0541,23.2220,0.0000,35.7240,-58.8802],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_511;
      nLastStroke := 511;
    ENDIF
    ! stroke 512: source stroke 236, grey70
    IF nLastStroke < 512 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[0.100,142.798,15.000],[0.00000000,0.42719020,0.90416178,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.2728,32.0241,21.6670,0.0000,36.3089,-58.6941],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_512;
      nLastStroke := 512;
    ENDIF
    ! stroke 513: source stroke 234, grey70
    IF nLastStroke < 513 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[3.508,95.607,15.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.7219,39.3399,9.6189,0.0000,41.0412,6.3626],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_513;
      nLastStroke := 513;
    ENDIF
    ! stroke 514: source stroke 234, grey70
    IF nLastStroke < 514 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[9.378,96.093,15.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.9742,38.9758,10.2306,0.0000,40.7936,7.1103],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_514;
      nLastStroke := 514;
    ENDIF
    ! stroke 515: source stroke 154, grey70
    IF nLastStroke < 515 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[47.633,154.722,15.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.6297,28.0534,27.9597,0.0000,33.9869,57.6041],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_515;
      nLastStroke := 515;
    ENDIF
    ! stroke 516: source stroke 154, grey70
    IF nLastStroke < 516 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[51.982,150.748,15.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.8088,28.5298,27.2151,0.0000,34.2551,58.4251],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_516;
      nLastStroke := 516;
    ENDIF
    ! stroke 517: source stroke 174, grey70
    IF nLastStroke < 517 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[86.851,191.638,15.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.0525,21.1239,38.4224,0.0000,30.4537,-0.2730],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_517;
      nLastStroke := 517;
    ENDIF
  ENDPROC
  PROC Stroke_406()
    MoveL [[2.650,205.304,6.000],[0.00000000,0.64062057,-0.76785760,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.650,205.304,5.000],[0.00000000,0.64062057,-0.76785760,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.650,205.304,0.000],[0.00000000,0.64062057,-0.76785760,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[5.443,199.516,-4.017],[0.00000000,0.64062057,-0.76785760,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[6.126,198.098,-5.000],[0.00000000,0.64238969,-0.76637816,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.456,197.415,-5.000],[0.00000000,0.64324182,-0.76566309,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[7.498,195.328,-5.000],[0.00000000,0.64585555,-0.76345963,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[7.510,195.305,-5.000],[0.00000000,0.64585555,-0.76345963,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[8.540,193.241,-5.000],[0.00000000,0.65114213,-0.75895582,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.628,191.208,-5.000],[0.00000000,0.65639730,-0.75441540,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[9.639,191.186,-5.000],[0.00000000,0.65639730,-0.75441540,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[10.715,189.174,-5.000],[0.00000000,0.66172286,-0.74974852,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.848,187.193,-5.000],[0.00000000,0.66701525,-0.74504406,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[11.859,187.173,-5.000],[0.00000000,0.66701525,-0.74504406,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[12.980,185.212,-5.000],[0.00000000,0.67236930,-0.74021586,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.157,183.283,-5.000],[0.00000000,0.67768840,-0.73534919,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[14.168,183.266,-5.000],[0.00000000,0.67768840,-0.73534919,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[15.335,181.354,-5.000],[0.00000000,0.68305970,-0.73036254,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.557,179.478,-5.000],[0.00000000,0.68839431,-0.72533666,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[16.567,179.463,-5.000],[0.00000000,0.68839431,-0.72533666,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[17.780,177.602,-5.000],[0.00000000,0.69377103,-0.72019564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.048,175.777,-5.000],[0.00000000,0.69910935,-0.71501477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[19.056,175.764,-5.000],[0.00000000,0.69910935,-0.71501477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[20.315,173.953,-5.000],[0.00000000,0.70447914,-0.70972470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.628,172.180,-5.000],[0.00000000,0.70980890,-0.70439430,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[21.636,172.169,-5.000],[0.00000000,0.70980890,-0.70439430,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[22.941,170.407,-5.000],[0.00000000,0.71515905,-0.69896176,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.298,168.685,-5.000],[0.00000000,0.72046762,-0.69348858,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[24.305,168.677,-5.000],[0.00000000,0.72046762,-0.69348858,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[25.656,166.964,-5.000],[0.00000000,0.72578519,-0.68792140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.059,165.293,-5.000],[0.00000000,0.73105975,-0.68231345,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[27.065,165.287,-5.000],[0.00000000,0.73105975,-0.68231345,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[28.463,163.623,-5.000],[0.00000000,0.73633175,-0.67662068,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.911,162.003,-5.000],[0.00000000,0.74155943,-0.67088719,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[29.915,161.998,-5.000],[0.00000000,0.74155943,-0.67088719,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[31.360,160.383,-5.000],[0.00000000,0.74677297,-0.66507904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.854,158.814,-5.000],[0.00000000,0.75194102,-0.65923038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[32.857,158.811,-5.000],[0.00000000,0.75194102,-0.65923038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[34.348,157.245,-5.000],[0.00000000,0.75708350,-0.65331813,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.888,155.726,-5.000],[0.00000000,0.76217949,-0.64736576,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.428,154.207,-5.000],[0.00000000,0.76471440,-0.64436937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[37.977,153.682,-5.000],[0.00000000,0.76560106,-0.64331564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[38.992,152.712,-4.122],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,0.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,5.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,6.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,15.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_407()
    MoveL [[1.084,178.207,6.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.084,178.207,5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.084,178.207,0.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.963,174.123,-5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[8.089,174.049,-5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[8.616,173.736,-5.000],[0.00000000,0.83315687,-0.55303673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[9.139,173.416,-5.000],[0.00000000,0.83132076,-0.55579294,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[9.662,173.096,-5.000],[0.00000000,0.82766099,-0.56122837,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[10.177,172.762,-5.000],[0.00000000,0.82396568,-0.56663970,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[10.182,172.759,-5.000],[0.00000000,0.82396568,-0.56663970,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[10.702,172.422,-5.000],[0.00000000,0.81845762,-0.57456690,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[11.209,172.065,-5.000],[0.00000000,0.81287329,-0.58244056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[11.733,171.696,-5.000],[0.00000000,0.81287329,-0.58244056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[12.763,170.970,-5.000],[0.00000000,0.80553387,-0.59254973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[13.756,170.193,-5.000],[0.00000000,0.79806874,-0.60256642,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[13.781,170.174,-5.000],[0.00000000,0.79806874,-0.60256642,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[14.799,169.377,-5.000],[0.00000000,0.79076005,-0.61212625,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[15.778,168.533,-5.000],[0.00000000,0.78333686,-0.62159743,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[15.805,168.510,-5.000],[0.00000000,0.78333686,-0.62159743,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[16.811,167.642,-5.000],[0.00000000,0.77610720,-0.63060100,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[17.776,166.728,-5.000],[0.00000000,0.76877406,-0.63952049,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[17.805,166.701,-5.000],[0.00000000,0.76877406,-0.63952049,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[18.798,165.760,-5.000],[0.00000000,0.76166502,-0.64797099,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[19.749,164.777,-5.000],[0.00000000,0.75446310,-0.65634247,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[19.779,164.746,-5.000],[0.00000000,0.75446310,-0.65634247,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[20.760,163.731,-5.000],[0.00000000,0.74750926,-0.66425138,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[21.697,162.677,-5.000],[0.00000000,0.74047253,-0.67208663,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[21.728,162.642,-5.000],[0.00000000,0.74047253,-0.67208663,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[22.696,161.553,-5.000],[0.00000000,0.73370154,-0.67947189,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[23.619,160.426,-5.000],[0.00000000,0.72685690,-0.68678894,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.650,160.388,-5.000],[0.00000000,0.72685690,-0.68678894,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[24.604,159.223,-5.000],[0.00000000,0.72028987,-0.69367320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[25.513,158.023,-5.000],[0.00000000,0.71365763,-0.70049467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[25.544,157.982,-5.000],[0.00000000,0.71365763,-0.70049467,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.484,156.742,-5.000],[0.00000000,0.70730973,-0.70690377,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[27.379,155.468,-5.000],[0.00000000,0.70090428,-0.71325535,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[27.409,155.424,-5.000],[0.00000000,0.70090428,-0.71325535,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[28.335,154.107,-5.000],[0.00000000,0.69478548,-0.71921703,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[29.214,152.758,-5.000],[0.00000000,0.68861598,-0.72512622,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[29.244,152.712,-5.000],[0.00000000,0.68861598,-0.72512622,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[30.154,151.318,-5.000],[0.00000000,0.68273181,-0.73066906,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[31.018,149.895,-5.000],[0.00000000,0.67680303,-0.73616415,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[31.047,149.846,-5.000],[0.00000000,0.67680303,-0.73616415,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[31.941,148.375,-5.000],[0.00000000,0.67394704,-0.73877966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.325,147.720,-5.000],[0.00000000,0.67268473,-0.73992923,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.812,146.890,-4.398],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,0.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,5.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,6.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,15.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_408()
    MoveL [[2.542,185.677,6.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.542,185.677,5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.542,185.677,0.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.422,181.594,-5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.666,180.261,-5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[12.275,179.900,-5.000],[0.00000000,0.83315782,-0.55303530,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[12.879,179.531,-5.000],[0.00000000,0.83132267,-0.55579009,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[13.483,179.161,-5.000],[0.00000000,0.82766297,-0.56122546,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[14.077,178.776,-5.000],[0.00000000,0.82396773,-0.56663673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[14.081,178.774,-5.000],[0.00000000,0.82396773,-0.56663673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[14.679,178.386,-5.000],[0.00000000,0.81846302,-0.57455921,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[15.262,177.975,-5.000],[0.00000000,0.81288214,-0.58242822,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[15.859,177.555,-5.000],[0.00000000,0.81288214,-0.58242822,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[17.038,176.724,-5.000],[0.00000000,0.80554300,-0.59253732,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[18.174,175.835,-5.000],[0.00000000,0.79807815,-0.60255395,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[18.194,175.820,-5.000],[0.00000000,0.79807815,-0.60255395,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[19.351,174.915,-5.000],[0.00000000,0.79076958,-0.61211394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[20.463,173.956,-5.000],[0.00000000,0.78334649,-0.62158529,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[20.485,173.937,-5.000],[0.00000000,0.78334649,-0.62158529,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[21.619,172.958,-5.000],[0.00000000,0.77611679,-0.63058919,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[22.706,171.929,-5.000],[0.00000000,0.76878360,-0.63950901,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[22.730,171.907,-5.000],[0.00000000,0.76878360,-0.63950901,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[23.841,170.855,-5.000],[0.00000000,0.76167440,-0.64795996,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[24.905,169.755,-5.000],[0.00000000,0.75447231,-0.65633188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[24.930,169.729,-5.000],[0.00000000,0.75447231,-0.65633188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[26.018,168.603,-5.000],[0.00000000,0.74751823,-0.66424130,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[27.058,167.433,-5.000],[0.00000000,0.74048123,-0.67207704,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[27.084,167.404,-5.000],[0.00000000,0.74048123,-0.67207704,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[28.150,166.205,-5.000],[0.00000000,0.73370993,-0.67946283,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[29.166,164.963,-5.000],[0.00000000,0.72686497,-0.68678040,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[29.193,164.932,-5.000],[0.00000000,0.72686497,-0.68678040,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[30.236,163.658,-5.000],[0.00000000,0.72029759,-0.69366518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[31.229,162.347,-5.000],[0.00000000,0.71366501,-0.70048715,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[31.256,162.312,-5.000],[0.00000000,0.71366501,-0.70048715,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[32.276,160.965,-5.000],[0.00000000,0.70731676,-0.70689674,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[33.247,159.582,-5.000],[0.00000000,0.70091094,-0.71324880,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[33.274,159.545,-5.000],[0.00000000,0.70091094,-0.71324880,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[34.271,158.124,-5.000],[0.00000000,0.69479180,-0.71921093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[35.220,156.670,-5.000],[0.00000000,0.68862194,-0.72512056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[35.246,156.630,-5.000],[0.00000000,0.68862194,-0.72512056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[36.221,155.136,-5.000],[0.00000000,0.68273744,-0.73066380,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[37.147,153.611,-5.000],[0.00000000,0.67680831,-0.73615929,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[37.173,153.568,-5.000],[0.00000000,0.67680831,-0.73615929,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[38.125,152.000,-5.000],[0.00000000,0.67394969,-0.73877724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[39.053,150.418,-5.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[39.803,149.137,-5.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,0.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,5.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,6.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,15.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_409()
    MoveL [[8.402,190.535,6.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.402,190.535,5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.402,190.535,0.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.244,186.474,-4.973],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[15.281,186.452,-5.000],[0.00000000,0.83488517,-0.55042415,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[15.934,186.064,-5.000],[0.00000000,0.83315854,-0.55303421,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[16.619,185.645,-5.000],[0.00000000,0.83132412,-0.55578791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[17.303,185.227,-5.000],[0.00000000,0.82766448,-0.56122323,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[17.976,184.790,-5.000],[0.00000000,0.82396930,-0.56663444,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[17.980,184.788,-5.000],[0.00000000,0.82396930,-0.56663444,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[18.656,184.350,-5.000],[0.00000000,0.81846720,-0.57455325,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[19.315,183.885,-5.000],[0.00000000,0.81288900,-0.58241864,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[19.984,183.414,-5.000],[0.00000000,0.81288900,-0.58241864,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[21.313,182.478,-5.000],[0.00000000,0.80555013,-0.59252763,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[22.592,181.477,-5.000],[0.00000000,0.79808555,-0.60254415,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[22.608,181.465,-5.000],[0.00000000,0.79808555,-0.60254415,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[23.903,180.453,-5.000],[0.00000000,0.79077712,-0.61210420,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[25.148,179.379,-5.000],[0.00000000,0.78335417,-0.62157562,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[25.165,179.364,-5.000],[0.00000000,0.78335417,-0.62157562,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[26.427,178.275,-5.000],[0.00000000,0.77612449,-0.63057972,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[27.637,177.129,-5.000],[0.00000000,0.76879132,-0.63949974,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[27.656,177.112,-5.000],[0.00000000,0.76879132,-0.63949974,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[28.884,175.949,-5.000],[0.00000000,0.76168204,-0.64795098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[30.061,174.732,-5.000],[0.00000000,0.75447986,-0.65632319,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[30.080,174.712,-5.000],[0.00000000,0.75447986,-0.65632319,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[31.276,173.475,-5.000],[0.00000000,0.74752562,-0.66423297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[32.419,172.189,-5.000],[0.00000000,0.74048846,-0.67206907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[32.440,172.166,-5.000],[0.00000000,0.74048846,-0.67206907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[33.604,170.856,-5.000],[0.00000000,0.73371696,-0.67945524,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[34.714,169.501,-5.000],[0.00000000,0.72687177,-0.68677320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[34.735,169.475,-5.000],[0.00000000,0.72687177,-0.68677320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[35.867,168.094,-5.000],[0.00000000,0.72030415,-0.69365837,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[36.945,166.670,-5.000],[0.00000000,0.71367131,-0.70048073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[36.968,166.641,-5.000],[0.00000000,0.71367131,-0.70048073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[38.068,165.188,-5.000],[0.00000000,0.70732279,-0.70689070,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[39.115,163.697,-5.000],[0.00000000,0.70091670,-0.71324314,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[39.138,163.665,-5.000],[0.00000000,0.70091670,-0.71324314,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[40.208,162.141,-5.000],[0.00000000,0.69479729,-0.71920563,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[41.225,160.582,-5.000],[0.00000000,0.68862715,-0.72511561,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[41.248,160.548,-5.000],[0.00000000,0.68862715,-0.72511561,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[42.288,158.954,-5.000],[0.00000000,0.68274238,-0.73065918,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[43.276,157.327,-5.000],[0.00000000,0.67681299,-0.73615500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[43.298,157.289,-5.000],[0.00000000,0.67681299,-0.73615500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[44.309,155.625,-5.000],[0.00000000,0.67395204,-0.73877510,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.693,154.970,-5.000],[0.00000000,0.67283403,-0.73979346,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[45.294,153.946,-4.257],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,0.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,5.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,6.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,15.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_410()
    MoveL [[76.032,132.829,6.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.032,132.829,5.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.032,132.829,0.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.890,131.711,-3.116],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.828,131.035,-5.000],[0.00000000,0.91547878,-0.40236625,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[84.567,130.864,-5.000],[0.00000000,0.91687538,-0.39917358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[86.431,130.570,-5.000],[0.00000000,0.92489974,-0.38021108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[88.295,130.275,-5.000],[0.00000000,0.93246192,-0.36126827,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[92.022,129.685,-5.000],[0.00000000,0.93830702,-0.34580332,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.733,129.000,-5.000],[0.00000000,0.94311771,-0.33245900,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[96.050,128.942,-5.000],[0.00000000,0.94369394,-0.33081981,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[100.078,128.198,-5.000],[0.00000000,0.94896327,-0.31538662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.088,127.366,-5.000],[0.00000000,0.95338329,-0.30176201,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[104.402,127.301,-5.000],[0.00000000,0.95384560,-0.30029746,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[108.726,126.404,-5.000],[0.00000000,0.95858564,-0.28480445,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.032,125.424,-5.000],[0.00000000,0.96261193,-0.27088425,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[113.343,125.354,-5.000],[0.00000000,0.96298518,-0.26955434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[117.961,124.303,-5.000],[0.00000000,0.96722121,-0.25393530,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.560,123.176,-5.000],[0.00000000,0.97084603,-0.23970394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.926,122.596,-5.000],[0.00000000,0.97311121,-0.23033577,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[125.316,122.500,-4.749],[0.00000000,0.97347555,-0.22879106,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[127.776,121.897,-3.166],[0.00000000,0.97198106,-0.23505917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.191,121.134,-1.583],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.606,120.371,0.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[132.606,120.371,5.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.606,120.371,6.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.606,120.371,15.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_411()
    MoveL [[75.145,140.388,6.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.145,140.388,5.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.145,140.388,0.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.439,138.710,-4.678],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[82.941,138.594,-5.000],[0.00000000,0.90967027,-0.41533120,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[86.175,137.850,-5.000],[0.00000000,0.90869023,-0.41747104,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.901,136.950,-5.000],[0.00000000,0.91723322,-0.39835062,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.627,136.049,-5.000],[0.00000000,0.92429740,-0.38167305,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.336,135.077,-5.000],[0.00000000,0.93023504,-0.36696427,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[97.633,134.999,-5.000],[0.00000000,0.93083553,-0.36543838,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[101.639,133.949,-5.000],[0.00000000,0.93713985,-0.34895401,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.626,132.832,-5.000],[0.00000000,0.94251295,-0.33416964,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[105.924,132.749,-5.000],[0.00000000,0.94300309,-0.33278399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[110.209,131.549,-5.000],[0.00000000,0.94863677,-0.31636731,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.476,130.287,-5.000],[0.00000000,0.95348398,-0.30144368,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[114.773,130.199,-5.000],[0.00000000,0.95388573,-0.30016999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[119.337,128.849,-5.000],[0.00000000,0.95890425,-0.28372989,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.884,127.442,-5.000],[0.00000000,0.96324690,-0.26861758,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.899,126.818,-5.000],[0.00000000,0.96544760,-0.26059726,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[127.635,126.280,-5.000],[0.00000000,0.96708020,-0.25447179,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[129.025,125.850,-4.091],[0.00000000,0.96835481,-0.24957755,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[132.146,124.864,-2.045],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.266,123.878,0.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.266,123.878,5.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.266,123.878,6.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.266,123.878,15.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_412()
    MoveL [[79.247,146.800,6.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.247,146.800,5.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.247,146.800,0.000],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[83.965,145.714,-3.026],[0.00000000,0.90982197,-0.41499878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.043,145.006,-5.000],[0.00000000,0.90230834,-0.43109125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[87.783,144.836,-5.000],[0.00000000,0.90046006,-0.43493872,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[91.508,143.625,-5.000],[0.00000000,0.90116900,-0.43346791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.233,142.414,-5.000],[0.00000000,0.90942857,-0.41586017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.941,141.151,-5.000],[0.00000000,0.91649129,-0.40005465,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[99.216,141.057,-5.000],[0.00000000,0.91710103,-0.39865487,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[103.200,139.700,-5.000],[0.00000000,0.92444511,-0.38131515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.166,138.296,-5.000],[0.00000000,0.93079042,-0.36555327,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[107.445,138.197,-5.000],[0.00000000,0.93129807,-0.36425801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[111.691,136.694,-5.000],[0.00000000,0.93784420,-0.34705656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.921,135.148,-5.000],[0.00000000,0.94354077,-0.33125641,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[116.203,135.045,-5.000],[0.00000000,0.94396382,-0.33004895,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[120.714,133.395,-5.000],[0.00000000,0.94978993,-0.31288829,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.211,131.705,-5.000],[0.00000000,0.95488211,-0.29698513,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.527,130.835,-5.000],[0.00000000,0.95771369,-0.28772293,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[127.903,130.694,-4.749],[0.00000000,0.95816438,-0.28621849,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[130.274,129.803,-3.166],[0.00000000,0.96455288,-0.26388963,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.689,129.040,-1.583],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.104,128.277,0.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.104,128.277,5.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.104,128.277,6.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.104,128.277,15.000],[0.00000000,0.96799254,-0.25097898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_413()
    MoveL [[144.395,54.405,6.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.395,54.405,5.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.395,54.405,0.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[147.088,53.271,-1.827],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.781,52.136,-3.653],[0.00000000,0.90324114,-0.42913336,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.763,51.288,-5.000],[0.00000000,0.90279530,-0.43007052,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[152.468,50.986,-5.000],[0.00000000,0.90263625,-0.43040422,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[155.113,49.854,-5.000],[0.00000000,0.90263625,-0.43040422,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.762,47.864,-5.000],[0.00000000,0.90128823,-0.43321994,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.386,45.816,-5.000],[0.00000000,0.89993143,-0.43603144,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[164.725,45.666,-5.000],[0.00000000,0.89993143,-0.43603144,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[169.010,43.769,-5.000],[0.00000000,0.89835174,-0.43927684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.267,41.809,-5.000],[0.00000000,0.89676035,-0.44251652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[173.604,41.655,-5.000],[0.00000000,0.89676035,-0.44251652,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[177.525,39.850,-5.000],[0.00000000,0.89488535,-0.44629611,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.415,37.980,-5.000],[0.00000000,0.89299441,-0.45006775,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[181.748,37.819,-5.000],[0.00000000,0.89299441,-0.45006775,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[185.305,36.109,-5.000],[0.00000000,0.89073550,-0.45452203,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.826,34.328,-5.000],[0.00000000,0.88845436,-0.45896497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[189.156,34.162,-5.000],[0.00000000,0.88845436,-0.45896497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[192.348,32.548,-5.000],[0.00000000,0.88568489,-0.46428684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.500,30.857,-5.000],[0.00000000,0.88288354,-0.46959201,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[195.826,30.683,-5.000],[0.00000000,0.88288354,-0.46959201,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[198.652,29.167,-5.000],[0.00000000,0.87941681,-0.47605260,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.433,27.570,-5.000],[0.00000000,0.87590280,-0.48248761,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[201.680,27.428,-5.000],[0.00000000,0.87590280,-0.48248761,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[202.345,27.045,-5.000],[0.00000000,0.87535575,-0.48347938,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.214,25.972,-3.653],[0.00000000,0.87381393,-0.48626045,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.722,24.472,-1.827],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,0.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,5.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,6.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,15.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_414()
    MoveL [[146.682,59.834,6.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.682,59.834,5.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.682,59.834,0.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[149.375,58.699,-1.827],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.069,57.564,-3.653],[0.00000000,0.90324101,-0.42913364,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.050,56.716,-5.000],[0.00000000,0.90279506,-0.43007101,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.755,56.414,-5.000],[0.00000000,0.90263599,-0.43040478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[157.427,55.271,-5.000],[0.00000000,0.90263599,-0.43040478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.112,53.266,-5.000],[0.00000000,0.90128790,-0.43322065,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.772,51.202,-5.000],[0.00000000,0.89993102,-0.43603229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[167.105,51.054,-5.000],[0.00000000,0.89993102,-0.43603229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[171.433,49.138,-5.000],[0.00000000,0.89835121,-0.43927793,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.732,47.160,-5.000],[0.00000000,0.89675970,-0.44251785,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[176.061,47.008,-5.000],[0.00000000,0.89675970,-0.44251785,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[180.031,45.181,-5.000],[0.00000000,0.89488448,-0.44629784,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.969,43.287,-5.000],[0.00000000,0.89299333,-0.45006989,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[184.293,43.131,-5.000],[0.00000000,0.89299333,-0.45006989,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[187.908,41.393,-5.000],[0.00000000,0.89073403,-0.45452490,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.487,39.584,-5.000],[0.00000000,0.88845251,-0.45896856,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[191.805,39.423,-5.000],[0.00000000,0.88845251,-0.45896856,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[195.066,37.774,-5.000],[0.00000000,0.88568230,-0.46429179,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.287,36.047,-5.000],[0.00000000,0.88288019,-0.46959831,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[198.596,35.881,-5.000],[0.00000000,0.88288019,-0.46959831,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[201.508,34.320,-5.000],[0.00000000,0.87941194,-0.47606159,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.372,32.674,-5.000],[0.00000000,0.87589638,-0.48249926,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[204.702,32.484,-5.000],[0.00000000,0.87589638,-0.48249926,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[205.368,32.102,-5.000],[0.00000000,0.87535016,-0.48348950,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.236,31.028,-3.653],[0.00000000,0.87381069,-0.48626626,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.745,29.529,-1.827],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,0.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,5.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,6.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,15.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_415()
    MoveL [[178.084,67.211,6.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.084,67.211,5.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.084,67.211,0.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[174.211,61.100,-4.522],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[173.801,60.453,-5.000],[0.00000000,0.97996344,0.19917746,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[173.395,59.812,-5.000],[0.00000000,0.97744236,0.21120236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[173.053,59.131,-5.000],[0.00000000,0.97363502,0.22811149,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[172.710,58.450,-5.000],[0.00000000,0.96954384,0.24491783,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[172.025,57.089,-5.000],[0.00000000,0.96533883,0.26099990,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[171.377,55.709,-5.000],[0.00000000,0.96098976,0.27658396,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[171.355,55.662,-5.000],[0.00000000,0.96090237,0.27688739,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[170.685,54.235,-5.000],[0.00000000,0.95558388,0.29471926,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[170.068,52.785,-5.000],[0.00000000,0.95011611,0.31189643,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[169.385,51.183,-5.000],[0.00000000,0.94700590,0.32121616,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[168.735,49.657,-5.000],[0.00000000,0.94228091,0.33482337,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[168.084,48.130,-5.000],[0.00000000,0.93739236,0.34827513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[167.498,46.579,-5.000],[0.00000000,0.93256023,0.36101443,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[166.911,45.027,-5.000],[0.00000000,0.92758139,0.37362115,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[166.827,44.806,-5.000],[0.00000000,0.92713503,0.37472743,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[166.198,43.144,-5.000],[0.00000000,0.92208684,0.38698302,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[165.570,41.481,-5.000],[0.00000000,0.91690506,0.39910539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[164.428,38.115,-5.000],[0.00000000,0.90663148,0.42192340,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[164.348,37.878,-5.000],[0.00000000,0.90614733,0.42296220,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[163.126,34.274,-5.000],[0.00000000,0.89544801,0.44516611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.011,30.636,-5.000],[0.00000000,0.88481050,0.46595104,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[161.934,30.386,-5.000],[0.00000000,0.88430088,0.46691750,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[160.742,26.497,-5.000],[0.00000000,0.87321571,0.48733389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.649,22.580,-5.000],[0.00000000,0.86226440,0.50645839,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[159.200,20.969,-5.000],[0.00000000,0.85899588,0.51198251,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[159.092,20.581,-4.749],[0.00000000,0.85820606,0.51330533,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[158.411,18.142,-3.166],[0.00000000,0.85900154,0.51197301,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.622,15.736,-1.583],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,0.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,5.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,6.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,15.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_416()
    MoveL [[185.509,65.535,6.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.509,65.535,5.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.509,65.535,0.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.226,58.778,-5.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[180.204,57.165,-5.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[179.450,55.975,-5.000],[0.00000000,0.98159913,0.19095328,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[178.715,54.773,-5.000],[0.00000000,0.97883820,0.20463572,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[177.980,53.571,-5.000],[0.00000000,0.97515161,0.22153855,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[177.281,52.348,-5.000],[0.00000000,0.97130460,0.23783896,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[177.249,52.291,-5.000],[0.00000000,0.97120354,0.23825129,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[176.518,51.012,-5.000],[0.00000000,0.96634185,0.25726141,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[175.839,49.703,-5.000],[0.00000000,0.96130322,0.27549252,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[175.069,48.218,-5.000],[0.00000000,0.95851432,0.28504439,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[174.344,46.822,-5.000],[0.00000000,0.95412087,0.29942173,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[173.619,45.425,-5.000],[0.00000000,0.94954055,0.31364430,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[172.960,43.997,-5.000],[0.00000000,0.94501239,0.32703452,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[172.300,42.568,-5.000],[0.00000000,0.94031882,0.34029476,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[172.186,42.320,-5.000],[0.00000000,0.93983142,0.34163855,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[171.470,40.768,-5.000],[0.00000000,0.93501412,0.35461047,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[170.753,39.216,-5.000],[0.00000000,0.93004394,0.36744833,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[169.443,36.057,-5.000],[0.00000000,0.92016700,0.39152610,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[169.336,35.800,-5.000],[0.00000000,0.91965283,0.39273232,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[167.919,32.383,-5.000],[0.00000000,0.90925179,0.41624653,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.619,28.921,-5.000],[0.00000000,0.89887091,0.43821352,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[166.519,28.656,-5.000],[0.00000000,0.89834014,0.43930058,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[165.118,24.928,-5.000],[0.00000000,0.88744835,0.46090718,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.827,21.161,-5.000],[0.00000000,0.87665258,0.48112394,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[163.411,19.946,-5.000],[0.00000000,0.87423113,0.48550996,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[162.822,18.226,-5.000],[0.00000000,0.86987535,0.49327160,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[162.350,16.850,-4.091],[0.00000000,0.86634751,0.49944169,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[161.330,13.740,-2.045],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,0.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,5.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,6.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,15.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_417()
    MoveL [[190.193,59.536,6.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.193,59.536,5.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.193,59.536,0.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.203,53.240,-4.659],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[185.911,52.779,-5.000],[0.00000000,0.98389781,0.17873190,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[185.505,52.138,-5.000],[0.00000000,0.98592636,0.16718017,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.720,51.096,-5.000],[0.00000000,0.98758122,0.15710929,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[183.935,50.054,-5.000],[0.00000000,0.98447759,0.17551035,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[183.188,48.984,-5.000],[0.00000000,0.98116062,0.19319380,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[183.143,48.921,-5.000],[0.00000000,0.98105582,0.19372525,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[182.351,47.788,-5.000],[0.00000000,0.97668546,0.21467536,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[181.614,46.619,-5.000],[0.00000000,0.97206484,0.23471249,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[180.753,45.254,-5.000],[0.00000000,0.96964923,0.24450024,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.953,43.987,-5.000],[0.00000000,0.96561075,0.25999207,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.154,42.720,-5.000],[0.00000000,0.96135004,0.27532909,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[178.424,41.412,-5.000],[0.00000000,0.95711461,0.28970956,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[177.695,40.103,-5.000],[0.00000000,0.95268440,0.30396125,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[177.545,39.835,-5.000],[0.00000000,0.95217630,0.30554918,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[176.741,38.393,-5.000],[0.00000000,0.94759979,0.31945992,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[175.936,36.950,-5.000],[0.00000000,0.94284378,0.33323506,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[175.199,35.473,-5.000],[0.00000000,0.93816753,0.34618158,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[174.461,33.995,-5.000],[0.00000000,0.93333245,0.35901328,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[174.325,33.722,-5.000],[0.00000000,0.93280282,0.36038716,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[173.519,32.107,-5.000],[0.00000000,0.92782927,0.37300516,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[172.713,30.493,-5.000],[0.00000000,0.92270624,0.38550381,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[171.229,27.204,-5.000],[0.00000000,0.91255912,0.40894481,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[171.104,26.926,-5.000],[0.00000000,0.91201801,0.41015016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[169.495,23.359,-5.000],[0.00000000,0.90132535,0.43314271,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.007,19.740,-5.000],[0.00000000,0.89067077,0.45464885,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[167.404,18.273,-5.000],[0.00000000,0.88780657,0.46021680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[167.251,17.901,-4.749],[0.00000000,0.88707612,0.46162317,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[166.770,16.729,-3.957],[0.00000000,0.88047909,0.47408499,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[166.289,15.558,-3.166],[0.00000000,0.87371216,0.48644328,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[165.499,13.152,-1.583],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,0.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,5.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,6.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,15.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_418()
    MoveL [[151.208,10.740,6.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.208,10.740,5.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.208,10.740,0.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.280,12.801,-1.827],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[155.352,14.862,-3.653],[0.00000000,0.98827358,0.15269361,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.851,16.410,-5.000],[0.00000000,0.98774434,0.15608048,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[157.385,16.961,-5.000],[0.00000000,0.98755303,0.15728641,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.572,20.251,-5.000],[0.00000000,0.98755303,0.15728641,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.746,24.561,-5.000],[0.00000000,0.98614622,0.16587837,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.768,29.013,-5.000],[0.00000000,0.98466466,0.17445775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.172,30.567,-5.000],[0.00000000,0.98466466,0.17445775,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.193,35.020,-5.000],[0.00000000,0.98324101,0.18231050,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.071,39.599,-5.000],[0.00000000,0.98175473,0.19015164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.818,41.661,-5.000],[0.00000000,0.98175473,0.19015164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.695,46.240,-5.000],[0.00000000,0.98033498,0.19734062,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.437,50.930,-5.000],[0.00000000,0.97886259,0.20451900,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.430,55.935,-5.000],[0.00000000,0.97886259,0.20451900,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[191.909,56.535,-5.000],[0.00000000,0.97867740,0.20540337,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[193.253,58.220,-3.653],[0.00000000,0.97815320,0.20788533,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.043,60.530,-1.827],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,0.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,5.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,6.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,15.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_419()
    MoveL [[147.054,14.916,6.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.054,14.916,5.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.054,14.916,0.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[149.126,16.977,-1.827],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.198,19.038,-3.653],[0.00000000,0.98827333,0.15269521,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.697,20.586,-5.000],[0.00000000,0.98774390,0.15608324,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[153.231,21.137,-5.000],[0.00000000,0.98755252,0.15728959,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[156.268,24.273,-5.000],[0.00000000,0.98755252,0.15728959,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.443,28.583,-5.000],[0.00000000,0.98614574,0.16588121,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.464,33.036,-5.000],[0.00000000,0.98466422,0.17446026,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[165.736,34.444,-5.000],[0.00000000,0.98466422,0.17446026,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[169.758,38.897,-5.000],[0.00000000,0.98324059,0.18231274,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.636,43.475,-5.000],[0.00000000,0.98175435,0.19015361,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.266,45.400,-5.000],[0.00000000,0.98175435,0.19015361,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.143,49.979,-5.000],[0.00000000,0.98033463,0.19734239,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.885,54.669,-5.000],[0.00000000,0.97886227,0.20452056,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.775,59.545,-5.000],[0.00000000,0.97886227,0.20452056,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[187.254,60.145,-5.000],[0.00000000,0.97867712,0.20540473,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[188.597,61.830,-3.653],[0.00000000,0.97815304,0.20788611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.388,64.139,-1.827],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,0.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,5.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,6.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,15.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_420()
    MoveL [[184.578,83.705,6.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.578,83.705,5.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.578,83.705,0.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.511,82.787,-3.136],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.443,82.241,-5.000],[0.00000000,0.92295040,-0.38491891,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[193.189,82.103,-5.000],[0.00000000,0.92409211,-0.38216981,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[195.045,81.869,-5.000],[0.00000000,0.93128240,-0.36429808,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[196.901,81.635,-5.000],[0.00000000,0.93805990,-0.34647312,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[198.861,81.388,-5.000],[0.00000000,0.94221727,-0.33500242,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[200.613,81.168,-5.000],[0.00000000,0.94316583,-0.33232246,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[202.356,80.892,-5.000],[0.00000000,0.94426934,-0.32917384,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[202.424,80.881,-5.000],[0.00000000,0.94441225,-0.32876361,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[204.100,80.616,-5.000],[0.00000000,0.94600580,-0.32414971,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[205.769,80.313,-5.000],[0.00000000,0.94767389,-0.31924002,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[205.835,80.301,-5.000],[0.00000000,0.94781182,-0.31883028,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[207.438,80.009,-5.000],[0.00000000,0.94913324,-0.31487472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[209.033,79.678,-5.000],[0.00000000,0.95053771,-0.31060919,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[209.098,79.664,-5.000],[0.00000000,0.95067128,-0.31020014,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[210.628,79.346,-5.000],[0.00000000,0.95173495,-0.30692113,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[212.150,78.986,-5.000],[0.00000000,0.95288873,-0.30332009,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[212.212,78.972,-5.000],[0.00000000,0.95301840,-0.30291241,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[213.672,78.627,-5.000],[0.00000000,0.95383348,-0.30033595,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[215.121,78.240,-5.000],[0.00000000,0.95474440,-0.29742751,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[215.180,78.224,-5.000],[0.00000000,0.95487050,-0.29702243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[216.570,77.852,-5.000],[0.00000000,0.95544123,-0.29518141,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[217.947,77.437,-5.000],[0.00000000,0.95611221,-0.29300077,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[218.003,77.420,-5.000],[0.00000000,0.95623488,-0.29260015,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[219.324,77.022,-5.000],[0.00000000,0.95656065,-0.29153340,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[220.629,76.578,-5.000],[0.00000000,0.95698965,-0.29012205,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[220.683,76.560,-5.000],[0.00000000,0.95710886,-0.28972853,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[221.661,76.228,-5.000],[0.00000000,0.95716889,-0.28953018,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[221.935,76.135,-4.819],[0.00000000,0.95718420,-0.28947953,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[223.171,75.663,-3.992],[0.00000000,0.95736407,-0.28888412,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[224.406,75.191,-3.166],[0.00000000,0.95007064,-0.31203490,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[224.986,74.873,-2.752],[0.00000000,0.94459336,-0.32824288,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[225.566,74.555,-2.339],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,0.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,5.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,6.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,15.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_421()
    MoveL [[183.373,91.220,6.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.373,91.220,5.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.373,91.220,0.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.679,89.861,-4.645],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[191.238,89.757,-5.000],[0.00000000,0.91806358,-0.39643318,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[194.500,89.150,-5.000],[0.00000000,0.91617393,-0.40078090,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.305,88.354,-5.000],[0.00000000,0.92328093,-0.38412541,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.307,87.936,-5.000],[0.00000000,0.92788340,-0.37287048,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[202.109,87.559,-5.000],[0.00000000,0.92850724,-0.37131430,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[203.896,87.117,-5.000],[0.00000000,0.92929561,-0.36933680,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[203.961,87.101,-5.000],[0.00000000,0.92944519,-0.36896020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[205.683,86.674,-5.000],[0.00000000,0.93092833,-0.36520192,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[207.393,86.203,-5.000],[0.00000000,0.93249556,-0.36118144,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[207.456,86.185,-5.000],[0.00000000,0.93264080,-0.36080623,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[209.104,85.731,-5.000],[0.00000000,0.93381809,-0.35774821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[210.737,85.229,-5.000],[0.00000000,0.93508829,-0.35441485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[210.798,85.210,-5.000],[0.00000000,0.93522988,-0.35404105,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[212.370,84.728,-5.000],[0.00000000,0.93611190,-0.35170231,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[213.927,84.197,-5.000],[0.00000000,0.93709407,-0.34907693,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[213.986,84.177,-5.000],[0.00000000,0.93723257,-0.34870491,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[215.484,83.666,-5.000],[0.00000000,0.93782410,-0.34711086,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[216.963,83.105,-5.000],[0.00000000,0.93852158,-0.34522057,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[217.020,83.084,-5.000],[0.00000000,0.93865741,-0.34485109,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[218.443,82.544,-5.000],[0.00000000,0.93895790,-0.34403206,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[219.846,81.954,-5.000],[0.00000000,0.93936865,-0.34290893,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[219.900,81.932,-5.000],[0.00000000,0.93950210,-0.34254315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[221.249,81.364,-5.000],[0.00000000,0.93950588,-0.34253277,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[222.575,80.744,-5.000],[0.00000000,0.93962268,-0.34221224,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[222.626,80.720,-5.000],[0.00000000,0.93975388,-0.34185180,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[223.901,80.124,-5.000],[0.00000000,0.93945043,-0.34268483,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[225.109,79.496,-5.000],[0.00000000,0.93926755,-0.34318576,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[225.151,79.475,-4.971],[0.00000000,0.93926101,-0.34320367,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[226.400,78.825,-4.091],[0.00000000,0.94074818,-0.33910598,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[227.635,78.148,-3.211],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[232.138,75.677,0.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[232.138,75.677,5.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.138,75.677,6.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.138,75.677,15.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_422()
    MoveL [[187.200,97.799,6.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.200,97.799,5.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.200,97.799,0.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.824,96.939,-2.939],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.065,96.336,-5.000],[0.00000000,0.91042232,-0.41368006,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[195.811,96.197,-5.000],[0.00000000,0.90853917,-0.41779968,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[199.708,95.073,-5.000],[0.00000000,0.90831157,-0.41829426,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.752,94.484,-5.000],[0.00000000,0.91331221,-0.40726013,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[203.605,93.950,-5.000],[0.00000000,0.91362374,-0.40656077,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[205.436,93.341,-5.000],[0.00000000,0.91409987,-0.40548911,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[205.497,93.321,-5.000],[0.00000000,0.91425113,-0.40514797,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[207.266,92.732,-5.000],[0.00000000,0.91562041,-0.40204387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[209.018,92.092,-5.000],[0.00000000,0.91707596,-0.39871254,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[209.077,92.071,-5.000],[0.00000000,0.91722317,-0.39837377,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[210.769,91.452,-5.000],[0.00000000,0.91825450,-0.39599076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[212.441,90.781,-5.000],[0.00000000,0.91938091,-0.39336845,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[212.498,90.758,-5.000],[0.00000000,0.91952482,-0.39303194,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[214.112,90.110,-5.000],[0.00000000,0.92022533,-0.39138898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[215.704,89.407,-5.000],[0.00000000,0.92102804,-0.38949627,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[215.759,89.383,-5.000],[0.00000000,0.92116927,-0.38916215,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[217.295,88.704,-5.000],[0.00000000,0.92153978,-0.38828395,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[218.806,87.970,-5.000],[0.00000000,0.92201805,-0.38714690,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[218.858,87.945,-5.000],[0.00000000,0.92215713,-0.38681550,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[220.316,87.236,-5.000],[0.00000000,0.92219257,-0.38673099,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[221.745,86.471,-5.000],[0.00000000,0.92233980,-0.38637972,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[221.795,86.444,-5.000],[0.00000000,0.92247718,-0.38605161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[223.174,85.706,-5.000],[0.00000000,0.92216695,-0.38679208,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[224.521,84.910,-5.000],[0.00000000,0.92197097,-0.38725899,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[224.568,84.882,-5.000],[0.00000000,0.92210701,-0.38693497,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[225.868,84.113,-5.000],[0.00000000,0.92143532,-0.38853179,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[225.938,84.067,-5.000],[0.00000000,0.92140463,-0.38860456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[227.131,83.286,-4.109],[0.00000000,0.92087868,-0.38984929,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[227.762,82.873,-3.638],[0.00000000,0.92651747,-0.37625176,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[228.394,82.459,-3.166],[0.00000000,0.93195165,-0.36258258,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[229.717,81.733,-2.222],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[232.835,80.023,0.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[232.835,80.023,5.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.835,80.023,6.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.835,80.023,15.000],[0.00000000,0.93883960,-0.34435478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_423()
    MoveL [[249.900,42.915,6.000],[0.00000000,0.80512221,-0.59310895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,42.915,5.000],[0.00000000,0.80512221,-0.59310895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,42.915,0.000],[0.00000000,0.80512221,-0.59310895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[248.898,43.915,-0.885],[0.00000000,0.80512221,-0.59310895,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[247.896,44.915,-1.770],[0.00000000,0.81160809,-0.58420228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[246.851,45.870,-2.654],[0.00000000,0.81799545,-0.57522470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[246.351,46.327,-3.077],[0.00000000,0.81799545,-0.57522470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[244.806,47.738,-4.385],[0.00000000,0.82350263,-0.56731246,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[244.055,48.373,-5.000],[0.00000000,0.82606468,-0.56357532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[243.208,49.089,-5.000],[0.00000000,0.82893328,-0.55934750,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[243.180,49.112,-5.000],[0.00000000,0.82893328,-0.55934750,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[241.554,50.486,-5.000],[0.00000000,0.83411433,-0.55159159,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.878,51.799,-5.000],[0.00000000,0.83922282,-0.54378769,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[239.847,51.823,-5.000],[0.00000000,0.83922282,-0.54378769,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[238.140,53.160,-5.000],[0.00000000,0.84408537,-0.53620881,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.386,54.435,-5.000],[0.00000000,0.84887947,-0.52858645,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[236.351,54.460,-5.000],[0.00000000,0.84887947,-0.52858645,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[234.563,55.760,-5.000],[0.00000000,0.85343369,-0.52120143,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.730,56.997,-5.000],[0.00000000,0.85792366,-0.51377718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[232.693,57.022,-5.000],[0.00000000,0.85792366,-0.51377718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[230.823,58.284,-5.000],[0.00000000,0.86218171,-0.50659916,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.911,59.483,-5.000],[0.00000000,0.86637970,-0.49938584,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[228.871,59.509,-5.000],[0.00000000,0.86637970,-0.49938584,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[226.919,60.733,-5.000],[0.00000000,0.87035516,-0.49242450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.928,61.895,-5.000],[0.00000000,0.87427469,-0.48543152,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[224.885,61.920,-5.000],[0.00000000,0.87427469,-0.48543152,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[222.851,63.107,-5.000],[0.00000000,0.87798212,-0.47869343,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.781,64.231,-5.000],[0.00000000,0.88163761,-0.47192704,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[220.735,64.256,-5.000],[0.00000000,0.88163761,-0.47192704,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[218.619,65.405,-5.000],[0.00000000,0.88509204,-0.46541602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.470,66.491,-5.000],[0.00000000,0.88849840,-0.45887972,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[216.421,66.516,-5.000],[0.00000000,0.88849840,-0.45887972,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[214.223,67.627,-5.000],[0.00000000,0.89171508,-0.45259718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.994,68.676,-5.000],[0.00000000,0.89488735,-0.44629210,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[211.942,68.700,-5.000],[0.00000000,0.89488735,-0.44629210,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[209.662,69.773,-5.000],[0.00000000,0.89931535,-0.43730069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.341,70.753,-5.000],[0.00000000,0.90365302,-0.42826536,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.740,72.697,-5.000],[0.00000000,0.90365302,-0.42826536,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[202.033,72.995,-5.000],[0.00000000,0.90436220,-0.42676576,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.048,73.834,-3.653],[0.00000000,0.90633989,-0.42254940,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.328,74.902,-1.827],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,0.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,5.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,6.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,15.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_424()
    MoveL [[249.900,50.970,6.000],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,50.970,5.000],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,50.970,0.000],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.297,51.567,-0.530],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.694,52.163,-1.060],[0.00000000,0.81781939,-0.57547498,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.046,52.711,-1.590],[0.00000000,0.82893103,-0.55935082,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.983,53.610,-2.461],[0.00000000,0.82893103,-0.55935082,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[245.272,55.056,-3.861],[0.00000000,0.83411215,-0.55159490,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.837,56.180,-5.000],[0.00000000,0.83827250,-0.54525151,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[243.508,56.438,-5.000],[0.00000000,0.83922069,-0.54379098,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[243.479,56.460,-5.000],[0.00000000,0.83922069,-0.54379098,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[241.687,57.863,-5.000],[0.00000000,0.84408330,-0.53621206,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.846,59.201,-5.000],[0.00000000,0.84887748,-0.52858966,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[239.815,59.224,-5.000],[0.00000000,0.84887748,-0.52858966,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[237.942,60.585,-5.000],[0.00000000,0.85343177,-0.52120458,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.023,61.880,-5.000],[0.00000000,0.85792181,-0.51378027,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[235.988,61.903,-5.000],[0.00000000,0.85792181,-0.51378027,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[234.035,63.222,-5.000],[0.00000000,0.86217994,-0.50660216,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.039,64.474,-5.000],[0.00000000,0.86637801,-0.49938877,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[232.002,64.497,-5.000],[0.00000000,0.86637801,-0.49938877,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[229.968,65.773,-5.000],[0.00000000,0.87035356,-0.49242734,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.894,66.983,-5.000],[0.00000000,0.87427317,-0.48543426,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[227.854,67.007,-5.000],[0.00000000,0.87427317,-0.48543426,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[225.740,68.240,-5.000],[0.00000000,0.87798067,-0.47869608,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.590,69.408,-5.000],[0.00000000,0.88163624,-0.47192959,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[223.546,69.432,-5.000],[0.00000000,0.88163624,-0.47192959,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[221.352,70.623,-5.000],[0.00000000,0.88509075,-0.46541848,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.124,71.749,-5.000],[0.00000000,0.88849718,-0.45888208,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[219.079,71.772,-5.000],[0.00000000,0.88849718,-0.45888208,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[216.805,72.922,-5.000],[0.00000000,0.89171394,-0.45259944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.499,74.006,-5.000],[0.00000000,0.89488627,-0.44629425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[214.451,74.029,-5.000],[0.00000000,0.89488627,-0.44629425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[212.097,75.137,-5.000],[0.00000000,0.89931301,-0.43730551,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.701,76.149,-5.000],[0.00000000,0.90364947,-0.42827286,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.894,78.179,-5.000],[0.00000000,0.90364947,-0.42827286,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[204.187,78.478,-5.000],[0.00000000,0.90435912,-0.42677228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[202.202,79.316,-3.653],[0.00000000,0.90633814,-0.42255316,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.482,80.385,-1.827],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,0.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,5.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,6.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,15.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_425()
    MoveL [[112.413,103.784,6.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.413,103.784,5.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.413,103.784,0.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[113.956,101.302,-1.827],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[115.498,98.820,-3.653],[0.00000000,0.73524751,-0.67779871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.675,97.015,-5.000],[0.00000000,0.73789888,-0.67491128,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[117.094,96.371,-5.000],[0.00000000,0.73884054,-0.67388030,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[118.472,94.255,-5.000],[0.00000000,0.73884054,-0.67388030,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.307,89.903,-5.000],[0.00000000,0.74623939,-0.66567768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.332,85.680,-5.000],[0.00000000,0.75354718,-0.65739383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[124.400,85.586,-5.000],[0.00000000,0.75354718,-0.65739383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[127.357,81.458,-5.000],[0.00000000,0.76112093,-0.64861000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.502,77.471,-5.000],[0.00000000,0.76859230,-0.63973891,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[130.567,77.389,-5.000],[0.00000000,0.76859230,-0.63973891,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[133.647,73.485,-5.000],[0.00000000,0.77630102,-0.63036237,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.912,69.735,-5.000],[0.00000000,0.78389536,-0.62089295,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.259,68.189,-5.000],[0.00000000,0.78389536,-0.62089295,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.763,67.611,-5.000],[0.00000000,0.78491586,-0.61960237,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[140.178,65.986,-3.653],[0.00000000,0.78776950,-0.61597014,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.152,63.830,-1.827],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,0.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,5.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,6.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,15.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_426()
    MoveL [[117.416,106.894,6.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.416,106.894,5.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.416,106.894,0.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[118.959,104.412,-1.827],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.502,101.930,-3.653],[0.00000000,0.73524638,-0.67779994,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.678,100.124,-5.000],[0.00000000,0.73789692,-0.67491343,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[122.097,99.481,-5.000],[0.00000000,0.73883829,-0.67388277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[123.410,97.466,-5.000],[0.00000000,0.73883829,-0.67388277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.172,93.225,-5.000],[0.00000000,0.74623708,-0.66568027,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.119,89.111,-5.000],[0.00000000,0.75354482,-0.65739654,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[129.190,89.011,-5.000],[0.00000000,0.75354482,-0.65739654,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[132.066,84.997,-5.000],[0.00000000,0.76111854,-0.64861280,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.124,81.120,-5.000],[0.00000000,0.76858988,-0.63974182,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[135.193,81.033,-5.000],[0.00000000,0.76858988,-0.63974182,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[138.182,77.244,-5.000],[0.00000000,0.77629861,-0.63036534,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.352,73.604,-5.000],[0.00000000,0.78389296,-0.62089598,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[142.603,72.168,-5.000],[0.00000000,0.78389296,-0.62089598,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[143.107,71.589,-5.000],[0.00000000,0.78491377,-0.61960501,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[144.522,69.964,-3.653],[0.00000000,0.78776831,-0.61597166,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.496,67.809,-1.827],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,0.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,5.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,6.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,15.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_427()
    MoveL [[131.398,37.061,6.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.398,37.061,5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.398,37.061,0.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.598,36.932,-3.625],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.400,36.883,-5.000],[0.00000000,0.95411598,-0.29943731,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[122.641,36.866,-5.000],[0.00000000,0.95407913,-0.29955469,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[119.683,36.806,-5.000],[0.00000000,0.95393539,-0.30001212,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.726,36.746,-5.000],[0.00000000,0.95369084,-0.30078859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.768,36.696,-5.000],[0.00000000,0.95344567,-0.30156485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[113.433,36.690,-5.000],[0.00000000,0.95344567,-0.30156485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[110.140,36.634,-5.000],[0.00000000,0.95324483,-0.30219910,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.848,36.587,-5.000],[0.00000000,0.95304357,-0.30283321,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[106.514,36.582,-5.000],[0.00000000,0.95304357,-0.30283321,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[102.887,36.530,-5.000],[0.00000000,0.95287569,-0.30336103,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.260,36.486,-5.000],[0.00000000,0.95270752,-0.30388875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[98.926,36.482,-5.000],[0.00000000,0.95270752,-0.30388875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[94.966,36.434,-5.000],[0.00000000,0.95256512,-0.30433485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.005,36.393,-5.000],[0.00000000,0.95242250,-0.30478087,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[90.672,36.390,-5.000],[0.00000000,0.95242250,-0.30478087,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[86.378,36.346,-5.000],[0.00000000,0.95230018,-0.30516286,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.084,36.308,-5.000],[0.00000000,0.95217770,-0.30554480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[81.750,36.305,-5.000],[0.00000000,0.95217770,-0.30554480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[77.123,36.265,-5.000],[0.00000000,0.95207150,-0.30587556,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.496,36.232,-5.000],[0.00000000,0.95196518,-0.30620629,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[71.582,36.225,-5.000],[0.00000000,0.95196518,-0.30620629,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[67.202,36.193,-5.000],[0.00000000,0.95191715,-0.30635558,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[66.443,36.188,-5.000],[0.00000000,0.95190882,-0.30638145,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[62.823,36.164,-2.737],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,0.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,5.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,6.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,15.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_428()
    MoveL [[134.115,29.951,6.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.115,29.951,5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.115,29.951,0.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.117,29.774,-5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[125.771,29.766,-5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[122.800,29.700,-5.000],[0.00000000,0.95407917,-0.29955458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.829,29.640,-5.000],[0.00000000,0.95393546,-0.30001191,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.859,29.579,-5.000],[0.00000000,0.95369090,-0.30078842,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.888,29.529,-5.000],[0.00000000,0.95344570,-0.30156474,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[113.556,29.523,-5.000],[0.00000000,0.95344570,-0.30156474,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[110.253,29.467,-5.000],[0.00000000,0.95324486,-0.30219901,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.949,29.420,-5.000],[0.00000000,0.95304359,-0.30283315,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[106.617,29.415,-5.000],[0.00000000,0.95304359,-0.30283315,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[102.982,29.363,-5.000],[0.00000000,0.95287571,-0.30336098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.346,29.318,-5.000],[0.00000000,0.95270754,-0.30388871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[99.014,29.314,-5.000],[0.00000000,0.95270754,-0.30388871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[95.046,29.266,-5.000],[0.00000000,0.95256513,-0.30433482,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.078,29.225,-5.000],[0.00000000,0.95242251,-0.30478085,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[90.746,29.222,-5.000],[0.00000000,0.95242251,-0.30478085,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[86.445,29.178,-5.000],[0.00000000,0.95230018,-0.30516284,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.145,29.140,-5.000],[0.00000000,0.95217771,-0.30554478,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[81.813,29.138,-5.000],[0.00000000,0.95217771,-0.30554478,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[77.180,29.097,-5.000],[0.00000000,0.95207150,-0.30587555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.547,29.064,-5.000],[0.00000000,0.95196518,-0.30620628,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[72.215,29.061,-5.000],[0.00000000,0.95196518,-0.30620628,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[67.250,29.025,-5.000],[0.00000000,0.95191715,-0.30635557,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.932,29.003,-5.000],[0.00000000,0.95188504,-0.30645534,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[62.285,28.992,-3.971],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,0.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,5.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,6.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,15.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_429()
    MoveL [[131.716,22.728,6.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.716,22.728,5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.716,22.728,0.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.943,22.600,-3.609],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.718,22.550,-5.000],[0.00000000,0.95411570,-0.29943818,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[122.959,22.534,-5.000],[0.00000000,0.95407920,-0.29955447,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[119.975,22.473,-5.000],[0.00000000,0.95393552,-0.30001170,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.992,22.412,-5.000],[0.00000000,0.95369095,-0.30078826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.008,22.362,-5.000],[0.00000000,0.95344574,-0.30156463,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[113.678,22.356,-5.000],[0.00000000,0.95344574,-0.30156463,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[110.365,22.300,-5.000],[0.00000000,0.95324488,-0.30219892,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.051,22.252,-5.000],[0.00000000,0.95304361,-0.30283309,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[106.720,22.247,-5.000],[0.00000000,0.95304361,-0.30283309,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[103.076,22.195,-5.000],[0.00000000,0.95287572,-0.30336093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.432,22.151,-5.000],[0.00000000,0.95270755,-0.30388868,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[99.101,22.147,-5.000],[0.00000000,0.95270755,-0.30388868,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[95.126,22.098,-5.000],[0.00000000,0.95256514,-0.30433479,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.151,22.057,-5.000],[0.00000000,0.95242251,-0.30478083,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[90.820,22.054,-5.000],[0.00000000,0.95242251,-0.30478083,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[86.513,22.010,-5.000],[0.00000000,0.95230019,-0.30516282,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.207,21.972,-5.000],[0.00000000,0.95217771,-0.30554477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[81.875,21.970,-5.000],[0.00000000,0.95217771,-0.30554477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[77.237,21.929,-5.000],[0.00000000,0.95207151,-0.30587554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.599,21.896,-5.000],[0.00000000,0.95196519,-0.30620627,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[71.677,21.889,-5.000],[0.00000000,0.95196519,-0.30620627,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_46, tBrush \WObj:=wCanvas;
    MoveL [[67.298,21.857,-5.000],[0.00000000,0.95191715,-0.30635557,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[66.539,21.852,-5.000],[0.00000000,0.95190883,-0.30638144,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[62.918,21.828,-2.737],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,0.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,5.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,6.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,15.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_430()
    MoveL [[60.484,17.155,6.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.484,17.155,5.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.484,17.155,0.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.625,19.948,-1.827],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.765,22.741,-3.653],[0.00000000,0.63803631,-0.77000628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.131,24.801,-5.000],[0.00000000,0.63804158,-0.77000191,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.905,25.535,-5.000],[0.00000000,0.63804346,-0.77000035,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.268,27.605,-5.000],[0.00000000,0.63804346,-0.77000035,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.006,31.705,-5.000],[0.00000000,0.63805975,-0.76998685,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.744,35.805,-5.000],[0.00000000,0.63807605,-0.76997335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[54.626,36.187,-5.000],[0.00000000,0.63807605,-0.76997335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[53.481,39.905,-5.000],[0.00000000,0.63809569,-0.76995707,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.336,43.622,-5.000],[0.00000000,0.63811533,-0.76994079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[52.219,44.004,-5.000],[0.00000000,0.63811533,-0.76994079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[51.191,47.340,-5.000],[0.00000000,0.63813947,-0.76992079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.163,50.676,-5.000],[0.00000000,0.63816361,-0.76990078,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[50.046,51.058,-5.000],[0.00000000,0.63816361,-0.76990078,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[49.136,54.011,-5.000],[0.00000000,0.63819399,-0.76987559,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.225,56.965,-5.000],[0.00000000,0.63822438,-0.76985041,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[48.176,57.125,-5.000],[0.00000000,0.63822438,-0.76985041,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[47.949,57.859,-5.000],[0.00000000,0.63822919,-0.76984641,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.315,59.918,-3.653],[0.00000000,0.63824272,-0.76983520,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.453,62.711,-1.827],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,0.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,5.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,6.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,15.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_431()
    MoveL [[54.854,15.422,6.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.854,15.422,5.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.854,15.422,0.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.995,18.215,-1.827],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.135,21.009,-3.653],[0.00000000,0.63803631,-0.77000628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.501,23.068,-5.000],[0.00000000,0.63804158,-0.77000191,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[52.275,23.802,-5.000],[0.00000000,0.63804346,-0.77000035,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[51.638,25.872,-5.000],[0.00000000,0.63804346,-0.77000035,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.376,29.972,-5.000],[0.00000000,0.63805975,-0.76998685,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.114,34.072,-5.000],[0.00000000,0.63807605,-0.76997335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[48.996,34.454,-5.000],[0.00000000,0.63807605,-0.76997335,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[47.852,38.171,-5.000],[0.00000000,0.63809569,-0.76995707,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.707,41.888,-5.000],[0.00000000,0.63811533,-0.76994079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[46.589,42.271,-5.000],[0.00000000,0.63811533,-0.76994079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[45.562,45.606,-5.000],[0.00000000,0.63813947,-0.76992079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.534,48.941,-5.000],[0.00000000,0.63816361,-0.76990078,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[44.416,49.323,-5.000],[0.00000000,0.63816361,-0.76990078,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[43.506,52.276,-5.000],[0.00000000,0.63819399,-0.76987559,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.596,55.229,-5.000],[0.00000000,0.63822437,-0.76985041,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[42.547,55.389,-5.000],[0.00000000,0.63822437,-0.76985041,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[42.320,56.123,-5.000],[0.00000000,0.63822919,-0.76984641,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.685,58.182,-3.653],[0.00000000,0.63824272,-0.76983520,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.824,60.975,-1.827],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,0.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,5.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,6.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,15.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_432()
    MoveL [[19.252,56.774,6.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.252,56.774,5.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.252,56.774,0.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.556,59.613,-1.827],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.861,62.451,-3.653],[0.00000000,0.61791513,-0.78624480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.320,64.537,-5.000],[0.00000000,0.61980531,-0.78475561,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.128,65.280,-5.000],[0.00000000,0.62047772,-0.78422408,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[16.393,68.118,-5.000],[0.00000000,0.62047772,-0.78422408,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.103,73.101,-5.000],[0.00000000,0.62612199,-0.77972512,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.669,78.045,-5.000],[0.00000000,0.63173364,-0.77518554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[13.572,78.378,-5.000],[0.00000000,0.63173364,-0.77518554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[12.236,82.988,-5.000],[0.00000000,0.63814879,-0.76991306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.746,87.551,-5.000],[0.00000000,0.64451995,-0.76458750,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[10.641,87.874,-5.000],[0.00000000,0.64451995,-0.76458750,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[9.257,92.114,-5.000],[0.00000000,0.65185409,-0.75834441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.711,96.297,-5.000],[0.00000000,0.65912777,-0.75203097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[7.178,97.739,-5.000],[0.00000000,0.65912777,-0.75203097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.912,98.459,-5.000],[0.00000000,0.66019441,-0.75109476,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.165,100.480,-3.653],[0.00000000,0.66318187,-0.74845829,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.093,103.199,-1.827],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,0.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,5.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,6.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,15.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_433()
    MoveL [[13.531,55.372,6.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.531,55.372,5.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.531,55.372,0.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[12.835,58.210,-1.827],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.139,61.049,-3.653],[0.00000000,0.61791385,-0.78624581,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.599,63.135,-5.000],[0.00000000,0.61980310,-0.78475736,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[11.407,63.878,-5.000],[0.00000000,0.62047517,-0.78422610,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[10.689,66.650,-5.000],[0.00000000,0.62047517,-0.78422610,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.421,71.545,-5.000],[0.00000000,0.62611883,-0.77972765,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.013,76.401,-5.000],[0.00000000,0.63172989,-0.77518859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[7.912,76.748,-5.000],[0.00000000,0.63172989,-0.77518859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[6.605,81.257,-5.000],[0.00000000,0.63814411,-0.76991694,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.148,85.720,-5.000],[0.00000000,0.64451434,-0.76459222,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[5.038,86.059,-5.000],[0.00000000,0.64451434,-0.76459222,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[3.692,90.183,-5.000],[0.00000000,0.65184700,-0.75835050,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.823,92.535,-5.000],[0.00000000,0.65605903,-0.75470958,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.189,94.251,-3.856],[0.00000000,0.65911922,-0.75203846,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.003,97.460,-1.718],[0.00000000,0.65911922,-0.75203846,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[0.685,98.320,-1.146],[0.00000000,0.65362368,-0.75681972,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[0.393,99.188,-0.573],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,0.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,5.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,6.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,15.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_434()
    MoveL [[0.100,95.542,6.000],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.542,5.000],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.542,0.000],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.983,94.338,-0.933],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[1.866,93.134,-1.867],[0.00000000,0.76370526,-0.64556508,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[2.797,91.966,-2.800],[0.00000000,0.77009473,-0.63792954,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[4.004,90.450,-4.011],[0.00000000,0.77009473,-0.63792954,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[4.990,89.212,-5.000],[0.00000000,0.77150459,-0.63622376,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[5.791,88.207,-5.000],[0.00000000,0.77264732,-0.63483550,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[7.615,85.992,-5.000],[0.00000000,0.77518748,-0.63173125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[7.792,85.777,-5.000],[0.00000000,0.77518748,-0.63173125,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[9.438,83.777,-5.000],[0.00000000,0.77827699,-0.62792112,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.123,81.810,-5.000],[0.00000000,0.78134777,-0.62409588,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[11.302,81.601,-5.000],[0.00000000,0.78134777,-0.62409588,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[12.808,79.842,-5.000],[0.00000000,0.78515935,-0.61929378,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.357,78.121,-5.000],[0.00000000,0.78894143,-0.61446841,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[14.537,77.921,-5.000],[0.00000000,0.78894143,-0.61446841,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[15.906,76.400,-5.000],[0.00000000,0.79375348,-0.60823961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[17.247,75.002,-5.000],[0.00000000,0.79826478,-0.60230669,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[17.322,74.923,-4.932],[0.00000000,0.79851635,-0.60197312,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[18.739,73.446,-3.653],[0.00000000,0.80140800,-0.59811806,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.183,71.996,-2.374],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,0.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,5.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,6.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,15.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_435()
    MoveL [[0.100,105.195,6.000],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,105.195,5.000],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,105.195,0.000],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.219,103.668,-1.183],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.339,102.141,-2.367],[0.00000000,0.76148411,-0.64818357,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.498,100.644,-3.550],[0.00000000,0.76581610,-0.64305964,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.596,99.227,-4.670],[0.00000000,0.76581610,-0.64305964,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[4.919,98.810,-5.000],[0.00000000,0.76618039,-0.64262555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[6.499,96.772,-5.000],[0.00000000,0.76795897,-0.64049904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.435,94.342,-5.000],[0.00000000,0.77009327,-0.63793131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[8.616,94.115,-5.000],[0.00000000,0.77009327,-0.63793131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[10.371,91.912,-5.000],[0.00000000,0.77264530,-0.63483796,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.161,89.737,-5.000],[0.00000000,0.77518491,-0.63173440,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[12.345,89.513,-5.000],[0.00000000,0.77518491,-0.63173440,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[13.951,87.563,-5.000],[0.00000000,0.77827331,-0.62792567,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.594,85.644,-5.000],[0.00000000,0.78134300,-0.62410185,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[15.784,85.423,-5.000],[0.00000000,0.78134300,-0.62410185,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[17.237,83.726,-5.000],[0.00000000,0.78515222,-0.61930283,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.732,82.065,-5.000],[0.00000000,0.78893197,-0.61448056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[18.928,81.847,-5.000],[0.00000000,0.78893197,-0.61448056,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[20.226,80.405,-5.000],[0.00000000,0.79373850,-0.60825915,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[21.420,79.160,-5.000],[0.00000000,0.79797146,-0.60269524,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[21.569,79.004,-4.866],[0.00000000,0.79849597,-0.60200015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[22.911,77.604,-3.653],[0.00000000,0.80139788,-0.59813162,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.281,76.230,-2.441],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,0.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,5.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,6.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,15.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_436()
    MoveL [[52.360,91.481,6.000],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.360,91.481,5.000],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.360,91.481,0.000],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.101,94.119,-1.827],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.842,96.756,-3.653],[0.00000000,0.69099537,-0.72285918,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.933,98.710,-5.000],[0.00000000,0.68968618,-0.72410840,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.609,99.406,-5.000],[0.00000000,0.68921931,-0.72455279,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.943,100.836,-5.000],[0.00000000,0.68921931,-0.72455279,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[46.265,104.444,-5.000],[0.00000000,0.68529518,-0.72826541,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.664,108.088,-5.000],[0.00000000,0.68135106,-0.73195678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[44.561,108.323,-5.000],[0.00000000,0.68135106,-0.73195678,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[43.064,111.731,-5.000],[0.00000000,0.67681805,-0.73615034,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.651,115.175,-5.000],[0.00000000,0.67225923,-0.74031583,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[41.555,115.409,-5.000],[0.00000000,0.67225923,-0.74031583,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[40.239,118.618,-5.000],[0.00000000,0.66697273,-0.74508213,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.015,121.863,-5.000],[0.00000000,0.66165244,-0.74981067,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[38.927,122.096,-5.000],[0.00000000,0.66165244,-0.74981067,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[37.791,125.108,-5.000],[0.00000000,0.65542171,-0.75526312,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.755,128.156,-5.000],[0.00000000,0.64914605,-0.76066379,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[36.660,128.437,-5.000],[0.00000000,0.64914605,-0.76066379,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[36.413,129.164,-5.000],[0.00000000,0.64821501,-0.76145736,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[35.719,131.204,-3.653],[0.00000000,0.64559593,-0.76367919,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.830,133.988,-1.827],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,0.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,5.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,6.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.942,136.773,15.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_437()
    MoveL [[57.676,94.019,6.000],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.676,94.019,5.000],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.676,94.019,0.000],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.417,96.656,-1.827],[0.00000000,0.69276727,-0.72116123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.158,99.294,-3.653],[0.00000000,0.69099619,-0.72285840,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.249,101.248,-5.000],[0.00000000,0.68968760,-0.72410704,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.925,101.943,-5.000],[0.00000000,0.68922095,-0.72455123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.281,103.327,-5.000],[0.00000000,0.68922095,-0.72455123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[51.631,106.873,-5.000],[0.00000000,0.68529722,-0.72826350,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.058,110.455,-5.000],[0.00000000,0.68135349,-0.73195452,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[49.950,110.699,-5.000],[0.00000000,0.68135349,-0.73195452,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[48.485,114.036,-5.000],[0.00000000,0.67682110,-0.73614754,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.102,117.407,-5.000],[0.00000000,0.67226291,-0.74031249,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[47.001,117.653,-5.000],[0.00000000,0.67226291,-0.74031249,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[45.719,120.778,-5.000],[0.00000000,0.66697743,-0.74507792,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.527,123.939,-5.000],[0.00000000,0.66165817,-0.74980562,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[44.434,124.186,-5.000],[0.00000000,0.66165817,-0.74980562,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[43.335,127.100,-5.000],[0.00000000,0.65542914,-0.75525668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.333,130.048,-5.000],[0.00000000,0.64915520,-0.76065599,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[42.271,130.229,-5.000],[0.00000000,0.64915520,-0.76065599,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[42.024,130.955,-5.000],[0.00000000,0.64822296,-0.76145059,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.331,132.996,-3.653],[0.00000000,0.64560052,-0.76367531,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.442,135.780,-1.827],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,0.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,5.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,6.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.553,138.564,15.000],[0.00000000,0.64203179,-0.76667801,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_438()
    MoveL [[46.760,117.613,6.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.760,117.613,5.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.760,117.613,0.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.630,121.844,-2.737],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.695,125.342,-5.000],[0.00000000,0.56742415,-0.82342567,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.499,126.075,-5.000],[0.00000000,0.56782640,-0.82314833,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.322,130.294,-5.000],[0.00000000,0.57014482,-0.82154421,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.000,138.608,-5.000],[0.00000000,0.57014482,-0.82154421,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.387,144.387,-5.000],[0.00000000,0.57484709,-0.81826085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.641,150.127,-5.000],[0.00000000,0.57953046,-0.81495058,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.664,156.629,-5.000],[0.00000000,0.57953046,-0.81495058,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.919,162.370,-5.000],[0.00000000,0.58429775,-0.81153936,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.039,168.068,-5.000],[0.00000000,0.58904497,-0.80810026,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.467,175.864,-5.000],[0.00000000,0.58904497,-0.80810026,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.095,180.023,-5.000],[0.00000000,0.59144890,-0.80634248,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.848,180.741,-5.000],[0.00000000,0.59186498,-0.80603712,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[26.673,184.166,-2.737],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,0.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,5.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,6.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.252,188.308,15.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_439()
    MoveL [[54.345,116.990,6.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.345,116.990,5.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.345,116.990,0.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.885,122.457,-3.537],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.281,124.719,-5.000],[0.00000000,0.56646492,-0.82408585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.425,127.925,-5.000],[0.00000000,0.56782651,-0.82314826,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.903,133.376,-5.000],[0.00000000,0.57014505,-0.82154405,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.882,140.614,-5.000],[0.00000000,0.57014505,-0.82154405,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.269,146.393,-5.000],[0.00000000,0.57484732,-0.81826069,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.523,152.134,-5.000],[0.00000000,0.57953069,-0.81495042,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.498,158.794,-5.000],[0.00000000,0.57953069,-0.81495042,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.752,164.535,-5.000],[0.00000000,0.58429798,-0.81153920,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.872,170.233,-5.000],[0.00000000,0.58904520,-0.80810009,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.648,176.976,-5.000],[0.00000000,0.58904520,-0.80810009,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.875,182.350,-5.000],[0.00000000,0.59144902,-0.80634240,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.798,185.489,-5.000],[0.00000000,0.59285608,-0.80530843,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.038,187.703,-3.537],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,0.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,5.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,6.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.201,193.056,15.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_440()
    MoveL [[60.611,121.312,6.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.611,121.312,5.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.611,121.312,0.000],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.481,125.543,-2.737],[0.00000000,0.56550347,-0.82474592,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.546,129.041,-5.000],[0.00000000,0.56742433,-0.82342554,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.351,129.775,-5.000],[0.00000000,0.56782662,-0.82314818,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.173,133.993,-5.000],[0.00000000,0.57014527,-0.82154390,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.764,142.620,-5.000],[0.00000000,0.57014527,-0.82154390,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.151,148.399,-5.000],[0.00000000,0.57484754,-0.81826053,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.405,154.140,-5.000],[0.00000000,0.57953091,-0.81495026,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.331,160.960,-5.000],[0.00000000,0.57953091,-0.81495026,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.585,166.700,-5.000],[0.00000000,0.58429821,-0.81153904,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.706,172.398,-5.000],[0.00000000,0.58904542,-0.80809992,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.027,180.518,-5.000],[0.00000000,0.58904542,-0.80809992,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.655,184.677,-5.000],[0.00000000,0.59144913,-0.80634231,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.409,185.395,-5.000],[0.00000000,0.59186517,-0.80603699,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[40.234,188.819,-2.737],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,0.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,5.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,6.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.812,192.961,15.000],[0.00000000,0.59384759,-0.80457755,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_441()
    MoveL [[30.572,200.919,6.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.572,200.919,5.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.572,200.919,0.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[30.119,203.806,-1.827],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.665,206.693,-3.653],[0.00000000,0.58602627,-0.81029206,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.283,208.814,-5.000],[0.00000000,0.58938670,-0.80785105,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[29.147,209.569,-5.000],[0.00000000,0.59058120,-0.80697822,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[28.635,212.412,-5.000],[0.00000000,0.59058120,-0.80697822,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[28.316,214.183,-5.000],[0.00000000,0.59800200,-0.80149461,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[27.932,215.941,-5.000],[0.00000000,0.60537189,-0.79594276,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[27.917,216.007,-5.000],[0.00000000,0.60537189,-0.79594276,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[27.548,217.699,-5.000],[0.00000000,0.61070556,-0.79185776,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[27.133,219.380,-5.000],[0.00000000,0.61601167,-0.78773703,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[27.117,219.444,-5.000],[0.00000000,0.61601167,-0.78773703,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.718,221.061,-5.000],[0.00000000,0.62168460,-0.78326768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[26.272,222.666,-5.000],[0.00000000,0.62732510,-0.77875749,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.255,222.728,-5.000],[0.00000000,0.62732510,-0.77875749,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[25.826,224.270,-5.000],[0.00000000,0.63335786,-0.77385904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[25.350,225.798,-5.000],[0.00000000,0.63935238,-0.76891387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[25.331,225.859,-5.000],[0.00000000,0.63935238,-0.76891387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[24.875,227.325,-5.000],[0.00000000,0.64576445,-0.76353669,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[24.369,228.776,-5.000],[0.00000000,0.65213130,-0.75810604,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[24.348,228.835,-5.000],[0.00000000,0.65213130,-0.75810604,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[23.863,230.227,-5.000],[0.00000000,0.65893992,-0.75219558,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[23.328,231.600,-5.000],[0.00000000,0.66569497,-0.74622397,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[23.306,231.656,-5.000],[0.00000000,0.66569497,-0.74622397,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[22.793,232.973,-5.000],[0.00000000,0.67291366,-0.73972103,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[22.229,234.270,-5.000],[0.00000000,0.68006884,-0.73314826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[22.205,234.323,-5.000],[0.00000000,0.68006884,-0.73314826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.665,235.566,-5.000],[0.00000000,0.68770559,-0.72598968,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[21.422,236.066,-5.000],[0.00000000,0.69081633,-0.72303029,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[21.072,236.785,-4.500],[0.00000000,0.69526699,-0.71875156,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[20.480,238.005,-3.653],[0.00000000,0.69923553,-0.71489137,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[19.861,239.210,-2.806],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,0.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,5.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,6.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.810,243.204,15.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_442()
    MoveL [[36.391,201.832,6.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.391,201.832,5.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.391,201.832,0.000],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.938,204.720,-1.827],[0.00000000,0.58145273,-0.81358019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.485,207.607,-3.653],[0.00000000,0.58603209,-0.81028785,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.103,209.728,-5.000],[0.00000000,0.58939678,-0.80784369,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.966,210.483,-5.000],[0.00000000,0.59059280,-0.80696973,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.419,213.521,-5.000],[0.00000000,0.59059280,-0.80696973,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[34.086,215.367,-5.000],[0.00000000,0.59800968,-0.80148888,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[33.686,217.200,-5.000],[0.00000000,0.60537570,-0.79593986,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[33.673,217.260,-5.000],[0.00000000,0.60537570,-0.79593986,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[33.285,219.032,-5.000],[0.00000000,0.61070977,-0.79185452,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[32.851,220.793,-5.000],[0.00000000,0.61601626,-0.78773343,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[32.836,220.851,-5.000],[0.00000000,0.61601626,-0.78773343,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[32.416,222.554,-5.000],[0.00000000,0.62168966,-0.78326367,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[31.947,224.243,-5.000],[0.00000000,0.62733062,-0.77875304,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[31.931,224.300,-5.000],[0.00000000,0.62733062,-0.77875304,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[31.477,225.933,-5.000],[0.00000000,0.63336394,-0.77385407,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[30.973,227.551,-5.000],[0.00000000,0.63935901,-0.76890836,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[30.956,227.605,-5.000],[0.00000000,0.63935901,-0.76890836,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[30.469,229.170,-5.000],[0.00000000,0.64577173,-0.76353053,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[29.930,230.717,-5.000],[0.00000000,0.65213923,-0.75809922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[29.912,230.768,-5.000],[0.00000000,0.65213923,-0.75809922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[29.390,232.264,-5.000],[0.00000000,0.65894860,-0.75218797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[28.815,233.740,-5.000],[0.00000000,0.66570439,-0.74621556,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[28.796,233.788,-5.000],[0.00000000,0.66570439,-0.74621556,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[28.240,235.216,-5.000],[0.00000000,0.67292395,-0.73971167,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[27.628,236.622,-5.000],[0.00000000,0.68007997,-0.73313793,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[27.609,236.667,-5.000],[0.00000000,0.68007997,-0.73313793,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[27.017,238.027,-5.000],[0.00000000,0.68771767,-0.72597824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[26.662,238.757,-5.000],[0.00000000,0.69186615,-0.72202578,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[26.368,239.361,-4.580],[0.00000000,0.69528000,-0.71873898,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[25.720,240.695,-3.653],[0.00000000,0.69924200,-0.71488504,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[25.042,242.015,-2.726],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,0.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,5.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,6.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.050,245.895,15.000],[0.00000000,0.70318264,-0.71100926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_443()
    MoveL [[0.100,166.022,6.000],[0.00000000,0.64692417,-0.76255434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,166.022,5.000],[0.00000000,0.64692417,-0.76255434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,166.022,0.000],[0.00000000,0.64692417,-0.76255434,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.746,163.751,-1.476],[0.00000000,0.65369303,-0.75675982,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.393,161.479,-2.952],[0.00000000,0.66871068,-0.74352271,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.140,159.238,-4.428],[0.00000000,0.68336289,-0.73007887,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[2.430,158.371,-5.000],[0.00000000,0.68580793,-0.72778258,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[4.201,153.061,-5.000],[0.00000000,0.70046865,-0.71368317,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.972,147.752,-5.000],[0.00000000,0.71463719,-0.69949531,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.743,142.443,-5.000],[0.00000000,0.72834963,-0.68520567,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.514,137.133,-5.000],[0.00000000,0.74163727,-0.67080114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[9.641,136.752,-4.749],[0.00000000,0.74257652,-0.66976123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[10.443,134.349,-3.166],[0.00000000,0.74166643,-0.67076890,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.146,131.916,-1.583],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,0.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,5.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,6.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.849,129.483,15.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_444()
    MoveL [[0.100,190.425,6.000],[0.00000000,0.55727702,-0.83032663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,190.425,5.000],[0.00000000,0.55727702,-0.83032663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,190.425,0.000],[0.00000000,0.55727702,-0.83032663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.055,186.541,-2.500],[0.00000000,0.57113462,-0.82085641,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.010,182.656,-5.000],[0.00000000,0.58452788,-0.81137363,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.866,179.178,-5.000],[0.00000000,0.59616045,-0.80286532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.721,175.699,-5.000],[0.00000000,0.60747706,-0.79433722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.576,172.221,-5.000],[0.00000000,0.61849941,-0.78578526,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.431,168.742,-5.000],[0.00000000,0.62924675,-0.77720559,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.148,165.829,-5.000],[0.00000000,0.64073875,-0.76775899,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.864,162.916,-5.000],[0.00000000,0.65200030,-0.75821871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.662,160.024,-5.000],[0.00000000,0.66300675,-0.74861342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.459,157.132,-5.000],[0.00000000,0.67379881,-0.73891486,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.733,152.513,-5.000],[0.00000000,0.68655417,-0.72707866,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.007,147.893,-5.000],[0.00000000,0.69895667,-0.71516402,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.281,143.274,-5.000],[0.00000000,0.71102861,-0.70316308,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.555,138.655,-5.000],[0.00000000,0.72278976,-0.69106799,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[14.038,136.902,-5.000],[0.00000000,0.72833812,-0.68521791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[14.425,135.500,-4.091],[0.00000000,0.73273588,-0.68051313,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[15.334,132.356,-2.045],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,0.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,5.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,6.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.242,129.212,15.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_445()
    MoveL [[4.960,200.598,6.000],[0.00000000,0.55357185,-0.83280142,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.960,200.598,5.000],[0.00000000,0.55357185,-0.83280142,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.960,200.598,0.000],[0.00000000,0.55357185,-0.83280142,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[5.968,196.336,-2.737],[0.00000000,0.55357185,-0.83280142,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.801,192.813,-5.000],[0.00000000,0.54645765,-0.83748674,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.976,192.074,-5.000],[0.00000000,0.54496121,-0.83846125,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[7.807,187.775,-5.000],[0.00000000,0.55174541,-0.83401259,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.655,183.392,-5.000],[0.00000000,0.56692530,-0.82376920,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.502,179.009,-5.000],[0.00000000,0.58158319,-0.81348694,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.349,174.626,-5.000],[0.00000000,0.59576525,-0.80315862,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.196,170.244,-5.000],[0.00000000,0.60951108,-0.79277755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.766,167.298,-5.000],[0.00000000,0.62095441,-0.78384668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.335,164.353,-5.000],[0.00000000,0.63217569,-0.77482507,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.978,161.422,-5.000],[0.00000000,0.64314537,-0.76574410,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.620,158.492,-5.000],[0.00000000,0.65390958,-0.75657271,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.660,153.748,-5.000],[0.00000000,0.66718480,-0.74489224,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.699,149.005,-5.000],[0.00000000,0.68009832,-0.73312092,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.739,144.261,-5.000],[0.00000000,0.69267369,-0.72125111,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.779,139.518,-5.000],[0.00000000,0.70493175,-0.70927515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[17.865,139.125,-4.749],[0.00000000,0.70593338,-0.70827824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[18.407,136.651,-3.166],[0.00000000,0.72360013,-0.69021942,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.110,134.218,-1.583],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,0.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,5.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,6.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.814,131.785,15.000],[0.00000000,0.73481209,-0.67827073,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[20.385,131.948,-5.000],[0.00000000,0.96394856,-0.26608867,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[21.031,131.755,-5.000],[0.00000000,0.96381910,-0.26655722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.091,131.738,-5.000],[0.00000000,0.96370936,-0.26695367,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[22.304,131.377,-5.000],[0.00000000,0.96318974,-0.26882247,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[23.525,131.047,-5.000],[0.00000000,0.96276529,-0.27033866,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[23.587,131.031,-5.000],[0.00000000,0.96265600,-0.27072759,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[24.870,130.685,-5.000],[0.00000000,0.96195430,-0.27321040,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[26.161,130.369,-5.000],[0.00000000,0.96134307,-0.27535342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[26.224,130.353,-5.000],[0.00000000,0.96123384,-0.27573449,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[27.577,130.022,-5.000],[0.00000000,0.96105670,-0.27635127,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[28.941,129.734,-5.000],[0.00000000,0.96102333,-0.27646727,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[30.498,129.405,-5.000],[0.00000000,0.95842898,-0.28533119,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[33.419,128.788,-5.000],[0.00000000,0.95600036,-0.29336548,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.360,128.277,-5.000],[0.00000000,0.95386957,-0.30022131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[36.626,128.231,-5.000],[0.00000000,0.95342380,-0.30163397,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[39.832,127.675,-5.000],[0.00000000,0.95026629,-0.31143857,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.055,127.218,-5.000],[0.00000000,0.94736043,-0.32016904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[43.326,127.180,-5.000],[0.00000000,0.94689720,-0.32153646,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[46.820,126.685,-5.000],[0.00000000,0.94293243,-0.33298413,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.325,126.284,-5.000],[0.00000000,0.93916452,-0.34346762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[50.601,126.253,-5.000],[0.00000000,0.93867546,-0.34480195,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[52.492,126.036,-5.000],[0.00000000,0.93293129,-0.36005446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[54.383,125.820,-5.000],[0.00000000,0.92688805,-0.37533791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.131,125.695,-5.000],[0.00000000,0.92591474,-0.37773256,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.137,125.192,-3.096],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,0.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,5.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,6.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.022,124.375,15.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_447()
    MoveL [[9.904,131.890,6.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.904,131.890,5.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.904,131.890,0.000],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[14.675,129.642,-3.296],[0.00000000,0.94896600,-0.31537839,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[15.825,129.100,-4.091],[0.00000000,0.95037120,-0.31111829,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[16.985,128.579,-4.885],[0.00000000,0.94918271,-0.31472556,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[17.152,128.504,-5.000],[0.00000000,0.94918586,-0.31471605,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[18.144,128.058,-5.000],[0.00000000,0.94920031,-0.31467250,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[19.321,127.575,-5.000],[0.00000000,0.94932599,-0.31429313,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[19.376,127.553,-5.000],[0.00000000,0.94920746,-0.31465092,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[20.608,127.048,-5.000],[0.00000000,0.94897348,-0.31535587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[21.855,126.581,-5.000],[0.00000000,0.94884422,-0.31574458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.912,126.559,-5.000],[0.00000000,0.94872673,-0.31609744,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[23.216,126.071,-5.000],[0.00000000,0.94825976,-0.31749555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[24.534,125.619,-5.000],[0.00000000,0.94789332,-0.31858791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[24.593,125.599,-5.000],[0.00000000,0.94777644,-0.31893546,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[25.969,125.127,-5.000],[0.00000000,0.94805006,-0.31812117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[27.363,124.707,-5.000],[0.00000000,0.94847565,-0.31685002,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[28.939,124.231,-5.000],[0.00000000,0.94552175,-0.32555895,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[31.909,123.336,-5.000],[0.00000000,0.94333881,-0.33183110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.915,122.571,-5.000],[0.00000000,0.94149357,-0.33703095,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[35.169,122.506,-5.000],[0.00000000,0.94102387,-0.33834017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[38.428,121.677,-5.000],[0.00000000,0.93801252,-0.34660138,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.716,120.968,-5.000],[0.00000000,0.93529060,-0.35388061,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[41.976,120.912,-5.000],[0.00000000,0.93480631,-0.35515795,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[45.525,120.148,-5.000],[0.00000000,0.93091272,-0.36524171,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.096,119.497,-5.000],[0.00000000,0.92725047,-0.37444166,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[49.362,119.449,-5.000],[0.00000000,0.92674276,-0.37569649,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[53.200,118.750,-5.000],[0.00000000,0.92054557,-0.39063520,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.473,118.202,-5.000],[0.00000000,0.92173671,-0.38781625,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[57.047,118.106,-4.636],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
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
    MoveL [[16.615,123.910,-5.000],[0.00000000,0.93391392,-0.35749795,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[17.611,123.394,-5.000],[0.00000000,0.93430145,-0.35648394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[17.661,123.368,-5.000],[0.00000000,0.93418039,-0.35680106,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[18.912,122.719,-5.000],[0.00000000,0.93423487,-0.35665838,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[20.185,122.113,-5.000],[0.00000000,0.93439559,-0.35623712,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[20.238,122.088,-5.000],[0.00000000,0.93427551,-0.35655192,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[21.563,121.457,-5.000],[0.00000000,0.93405052,-0.35714091,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[22.907,120.868,-5.000],[0.00000000,0.93392863,-0.35745954,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[22.962,120.844,-5.000],[0.00000000,0.93380912,-0.35777162,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[24.362,120.231,-5.000],[0.00000000,0.93453298,-0.35587653,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[25.785,119.678,-5.000],[0.00000000,0.93540799,-0.35357021,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[27.381,119.058,-5.000],[0.00000000,0.93213266,-0.36211697,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[30.400,117.884,-5.000],[0.00000000,0.93022443,-0.36699117,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.473,116.861,-5.000],[0.00000000,0.92867087,-0.37090487,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[33.711,116.781,-5.000],[0.00000000,0.92819127,-0.37210343,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[37.023,115.678,-5.000],[0.00000000,0.92535639,-0.37909833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.378,114.715,-5.000],[0.00000000,0.92282940,-0.38520891,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[40.626,114.644,-5.000],[0.00000000,0.92233570,-0.38638951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[44.230,113.610,-5.000],[0.00000000,0.91854262,-0.39532197,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.868,112.709,-5.000],[0.00000000,0.91499897,-0.40345618,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[48.123,112.645,-5.000],[0.00000000,0.91448251,-0.40462542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[52.017,111.680,-5.000],[0.00000000,0.91429515,-0.40504862,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[52.766,111.555,-5.000],[0.00000000,0.91576865,-0.40170608,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.974,111.018,-2.967],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,0.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,5.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,6.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.656,110.235,15.000],[0.00000000,0.92194492,-0.38732101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_449()
    MoveL [[67.419,106.428,6.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[67.419,106.428,5.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[67.419,106.428,0.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[66.577,108.816,-1.583],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.734,111.204,-3.166],[0.00000000,0.73983395,-0.67278952,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[65.417,112.430,-3.957],[0.00000000,0.72848643,-0.68506023,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[65.100,113.656,-4.749],[0.00000000,0.71692465,-0.69715067,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[65.074,113.755,-4.813],[0.00000000,0.71658593,-0.69749882,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[64.999,114.045,-5.000],[0.00000000,0.71507210,-0.69905071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[64.414,116.307,-5.000],[0.00000000,0.70313036,-0.71106096,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.821,118.874,-5.000],[0.00000000,0.68952099,-0.72426570,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[63.811,118.920,-5.000],[0.00000000,0.68935960,-0.72441932,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[63.207,121.534,-5.000],[0.00000000,0.67319054,-0.73946906,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.703,124.169,-5.000],[0.00000000,0.65688157,-0.75399377,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.170,126.952,-5.000],[0.00000000,0.64683833,-0.76262716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.651,129.661,-5.000],[0.00000000,0.63234092,-0.77469024,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.133,132.369,-5.000],[0.00000000,0.61751124,-0.78656206,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.741,135.099,-5.000],[0.00000000,0.60274111,-0.79793681,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.350,137.830,-5.000],[0.00000000,0.58763809,-0.80912390,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[60.319,138.043,-5.000],[0.00000000,0.58681166,-0.80972345,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[59.912,140.880,-5.000],[0.00000000,0.57129738,-0.82074314,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.505,143.717,-5.000],[0.00000000,0.55540993,-0.83157670,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.221,146.569,-5.000],[0.00000000,0.53959491,-0.84192478,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.937,149.421,-5.000],[0.00000000,0.52339679,-0.85208908,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[58.756,151.227,-5.000],[0.00000000,0.51585274,-0.85667727,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[58.322,155.585,-5.000],[0.00000000,0.50616838,-0.86243468,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.215,156.336,-5.000],[0.00000000,0.50773448,-0.86151361,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.705,159.921,-2.737],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,0.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,5.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,6.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.088,164.256,15.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_450()
    MoveL [[64.003,103.653,6.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.003,103.653,5.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.003,103.653,0.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[62.720,107.289,-2.410],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.825,109.825,-4.091],[0.00000000,0.75178289,-0.65941071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[61.361,111.204,-5.000],[0.00000000,0.74605688,-0.66588222,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[60.966,112.374,-5.000],[0.00000000,0.74114317,-0.67134701,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[60.108,114.922,-5.000],[0.00000000,0.72796556,-0.68561370,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.320,117.494,-5.000],[0.00000000,0.71461919,-0.69951370,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[59.305,117.542,-5.000],[0.00000000,0.71445680,-0.69967955,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[58.502,120.162,-5.000],[0.00000000,0.69848146,-0.71562815,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.804,122.811,-5.000],[0.00000000,0.68234023,-0.73103475,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.065,125.614,-5.000],[0.00000000,0.67259152,-0.74001395,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.347,128.340,-5.000],[0.00000000,0.65827295,-0.75277933,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.628,131.066,-5.000],[0.00000000,0.64360770,-0.76535555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.045,133.824,-5.000],[0.00000000,0.62898332,-0.77741880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.462,136.582,-5.000],[0.00000000,0.61401264,-0.78929619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[54.415,136.801,-5.000],[0.00000000,0.61319420,-0.78993220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[53.809,139.669,-5.000],[0.00000000,0.59779528,-0.80164881,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.202,142.537,-5.000],[0.00000000,0.58200992,-0.81318168,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.727,145.429,-5.000],[0.00000000,0.56627571,-0.82421588,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.252,148.322,-5.000],[0.00000000,0.55014586,-0.83506858,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[52.142,148.991,-5.000],[0.00000000,0.54745979,-0.83683199,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[51.684,151.783,-5.000],[0.00000000,0.53379770,-0.84561221,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.225,154.575,-5.000],[0.00000000,0.51977486,-0.85430328,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.758,157.860,-5.000],[0.00000000,0.51708357,-0.85593492,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.428,160.178,-3.537],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,0.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,5.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,6.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.631,165.780,15.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_451()
    MoveL [[59.601,103.669,6.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.601,103.669,5.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.601,103.669,0.000],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.758,106.058,-1.583],[0.00000000,0.75412104,-0.65673545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.916,108.446,-3.166],[0.00000000,0.76297738,-0.64642518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.945,110.785,-4.749],[0.00000000,0.76437802,-0.64476836,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[56.859,110.992,-4.889],[0.00000000,0.76372335,-0.64554368,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[56.790,111.156,-5.000],[0.00000000,0.76290196,-0.64651419,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[55.801,113.538,-5.000],[0.00000000,0.75082831,-0.66049742,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.818,116.114,-5.000],[0.00000000,0.73774718,-0.67507711,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[54.800,116.164,-5.000],[0.00000000,0.73758593,-0.67525328,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[53.798,118.789,-5.000],[0.00000000,0.72182156,-0.69207922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.905,121.454,-5.000],[0.00000000,0.70586197,-0.70834941,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.961,124.275,-5.000],[0.00000000,0.69640740,-0.71764666,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.042,127.019,-5.000],[0.00000000,0.68228371,-0.73108751,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.124,129.762,-5.000],[0.00000000,0.66779907,-0.74434159,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.349,132.549,-5.000],[0.00000000,0.65333307,-0.75707060,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.574,135.336,-5.000],[0.00000000,0.63850732,-0.76961575,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[48.507,135.576,-5.000],[0.00000000,0.63764473,-0.77033058,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[47.703,138.466,-5.000],[0.00000000,0.62241209,-0.78268971,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.900,141.356,-5.000],[0.00000000,0.60678188,-0.79486839,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.235,144.282,-5.000],[0.00000000,0.59117897,-0.80654041,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.571,147.207,-5.000],[0.00000000,0.57516993,-0.81803396,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.098,149.294,-5.000],[0.00000000,0.56702340,-0.82370168,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.613,151.430,-5.000],[0.00000000,0.54999821,-0.83516584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.128,153.565,-5.000],[0.00000000,0.53261445,-0.84635799,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.021,154.317,-5.000],[0.00000000,0.52960909,-0.84824184,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.511,157.901,-2.737],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,0.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,5.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,6.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.894,162.237,15.000],[0.00000000,0.51518194,-0.85708084,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_452()
    MoveL [[43.409,131.729,6.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.409,131.729,5.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.409,131.729,0.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.224,136.982,-3.365],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.649,139.533,-5.000],[0.00000000,0.53860463,-0.84255863,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.482,140.273,-5.000],[0.00000000,0.53550830,-0.84452996,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[40.956,143.607,-5.000],[0.00000000,0.53842006,-0.84267659,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[40.907,143.918,-5.000],[0.00000000,0.53995172,-0.84169599,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[40.431,146.940,-5.000],[0.00000000,0.55745590,-0.83020655,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.912,149.955,-5.000],[0.00000000,0.57583820,-0.81756368,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[39.858,150.265,-5.000],[0.00000000,0.57740209,-0.81645994,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[39.393,152.970,-5.000],[0.00000000,0.59421152,-0.80430881,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.881,155.666,-5.000],[0.00000000,0.61200736,-0.79085207,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[38.823,155.976,-5.000],[0.00000000,0.61363129,-0.78959270,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[38.370,158.362,-5.000],[0.00000000,0.63002566,-0.77657432,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.868,160.739,-5.000],[0.00000000,0.64750730,-0.76205924,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[37.803,161.047,-5.000],[0.00000000,0.64922230,-0.76059872,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[37.365,163.116,-5.000],[0.00000000,0.66547821,-0.74641728,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.874,165.172,-5.000],[0.00000000,0.68292096,-0.73049227,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[36.601,166.315,-5.000],[0.00000000,0.68976243,-0.72403577,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[36.383,167.229,-5.000],[0.00000000,0.69954352,-0.71458999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[36.213,167.870,-5.000],[0.00000000,0.70683467,-0.70737879,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[36.143,168.136,-4.828],[0.00000000,0.70983249,-0.70437052,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[36.122,168.213,-4.779],[0.00000000,0.71032627,-0.70387257,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[35.902,169.044,-4.241],[0.00000000,0.71903207,-0.69497689,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[35.666,169.871,-3.703],[0.00000000,0.72808462,-0.68548726,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.548,170.285,-3.435],[0.00000000,0.74481642,-0.66726944,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.430,170.699,-3.166],[0.00000000,0.76108777,-0.64864891,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.245,171.087,-2.897],[0.00000000,0.77428148,-0.63284136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[35.061,171.476,-2.628],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,0.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,5.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,6.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.259,175.275,15.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_453()
    MoveL [[50.964,130.809,6.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.964,130.809,5.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.964,130.809,0.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.230,138.501,-4.928],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[49.205,138.613,-5.000],[0.00000000,0.54928464,-0.83563532,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[48.475,141.850,-5.000],[0.00000000,0.55119170,-0.83437864,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.688,145.192,-5.000],[0.00000000,0.56952322,-0.82197524,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[47.618,145.492,-5.000],[0.00000000,0.57095832,-0.82097905,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[46.901,148.534,-5.000],[0.00000000,0.58963878,-0.80766708,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.119,151.560,-5.000],[0.00000000,0.60904108,-0.79313868,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[46.043,151.856,-5.000],[0.00000000,0.61048411,-0.79202851,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[45.337,154.586,-5.000],[0.00000000,0.62870015,-0.77764781,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.560,157.296,-5.000],[0.00000000,0.64770286,-0.76189304,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[44.476,157.588,-5.000],[0.00000000,0.64917071,-0.76064275,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[43.783,160.006,-5.000],[0.00000000,0.66727856,-0.74480825,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.010,162.400,-5.000],[0.00000000,0.68620936,-0.72740409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[42.918,162.686,-5.000],[0.00000000,0.68771558,-0.72598022,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[42.237,164.794,-5.000],[0.00000000,0.70610655,-0.70810560,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[41.853,165.833,-5.000],[0.00000000,0.71579752,-0.69830790,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[41.469,166.872,-5.000],[0.00000000,0.72531946,-0.68841244,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[41.047,168.016,-5.000],[0.00000000,0.73169674,-0.68163031,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.701,168.951,-5.000],[0.00000000,0.74348897,-0.66874820,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.319,169.871,-5.000],[0.00000000,0.75558313,-0.65505277,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[40.291,169.939,-5.000],[0.00000000,0.75598389,-0.65459023,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[39.937,170.792,-5.000],[0.00000000,0.76612812,-0.64268787,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[39.775,171.150,-5.000],[0.00000000,0.77054509,-0.63738549,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[39.556,171.633,-4.668],[0.00000000,0.77644988,-0.63017901,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[39.175,172.475,-4.091],[0.00000000,0.78440295,-0.62025157,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[38.779,173.310,-3.513],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,0.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,5.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,6.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.370,178.389,15.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_454()
    MoveL [[57.394,134.882,6.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.394,134.882,5.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.394,134.882,0.000],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.240,140.002,-3.280],[0.00000000,0.54921849,-0.83567880,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.635,142.686,-5.000],[0.00000000,0.56245726,-0.82682636,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[55.468,143.427,-5.000],[0.00000000,0.56608387,-0.82434765,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.944,145.102,-5.000],[0.00000000,0.58254840,-0.81279601,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[54.420,146.777,-5.000],[0.00000000,0.59866790,-0.80099734,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[54.331,147.063,-5.000],[0.00000000,0.59999575,-0.80000319,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[53.372,150.128,-5.000],[0.00000000,0.61957246,-0.78493946,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.327,153.165,-5.000],[0.00000000,0.63970350,-0.76862177,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[52.231,153.444,-5.000],[0.00000000,0.64101489,-0.76752844,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[51.282,156.202,-5.000],[0.00000000,0.66023612,-0.75105810,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[50.761,157.564,-5.000],[0.00000000,0.67022469,-0.74215825,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[50.239,158.926,-5.000],[0.00000000,0.68003409,-0.73318049,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[50.135,159.196,-5.000],[0.00000000,0.68133604,-0.73197077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[49.665,160.423,-5.000],[0.00000000,0.69103083,-0.72282529,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[49.195,161.650,-5.000],[0.00000000,0.70056194,-0.71359160,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[48.674,162.855,-5.000],[0.00000000,0.71054336,-0.70365342,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[48.152,164.061,-5.000],[0.00000000,0.72034038,-0.69362075,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[48.040,164.320,-5.000],[0.00000000,0.72163183,-0.69227704,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[47.575,165.396,-5.000],[0.00000000,0.73152584,-0.68181372,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[47.109,166.473,-5.000],[0.00000000,0.74123894,-0.67124127,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[46.587,167.523,-5.000],[0.00000000,0.75137672,-0.65987349,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[46.065,168.572,-5.000],[0.00000000,0.76130901,-0.64838923,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[45.497,169.714,-5.000],[0.00000000,0.76724175,-0.64135800,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[45.020,170.672,-5.000],[0.00000000,0.78000706,-0.62577071,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[44.496,171.606,-5.000],[0.00000000,0.79288067,-0.60937694,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[44.464,171.663,-5.000],[0.00000000,0.79319415,-0.60896883,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[44.425,171.732,-5.000],[0.00000000,0.79404173,-0.60786325,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[43.972,172.539,-4.422],[0.00000000,0.80383718,-0.59484939,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[43.446,173.395,-3.794],[0.00000000,0.81450830,-0.58015190,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[42.920,174.251,-3.166],[0.00000000,0.80350939,-0.59529208,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[42.705,174.705,-2.852],[0.00000000,0.79540063,-0.60608402,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[42.490,175.159,-2.538],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,0.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,5.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,6.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.750,178.828,15.000],[0.00000000,0.78714694,-0.61676551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_455()
    MoveL [[47.409,157.040,6.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.409,157.040,5.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.409,157.040,0.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.511,158.453,-1.583],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.613,159.866,-3.166],[0.00000000,0.21387903,-0.97686015,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.593,161.444,-4.749],[0.00000000,0.22156891,-0.97514472,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[53.907,161.695,-5.000],[0.00000000,0.21963003,-0.97558323,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[54.771,162.384,-5.000],[0.00000000,0.21429150,-0.97676976,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[57.929,164.902,-5.000],[0.00000000,0.19591789,-0.98062030,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.074,167.438,-5.000],[0.00000000,0.17886302,-0.98387399,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[61.349,167.659,-5.000],[0.00000000,0.17724172,-0.98416735,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[64.768,170.416,-5.000],[0.00000000,0.15802417,-0.98743524,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.175,173.189,-5.000],[0.00000000,0.13998111,-0.99015417,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[68.450,173.413,-5.000],[0.00000000,0.13841989,-0.99037363,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[72.131,176.409,-5.000],[0.00000000,0.11821975,-0.99298746,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.800,179.420,-5.000],[0.00000000,0.09904790,-0.99508267,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[76.074,179.645,-5.000],[0.00000000,0.09752413,-0.99523316,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[80.017,182.880,-5.000],[0.00000000,0.07613659,-0.99709740,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.949,186.130,-5.000],[0.00000000,0.05561462,-0.99845231,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[85.052,187.041,-5.000],[0.00000000,0.04950444,-0.99877390,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[86.740,188.436,-5.000],[0.00000000,0.03353901,-0.99943741,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.428,189.831,-5.000],[0.00000000,0.01743799,-0.99984795,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[89.037,190.283,-5.000],[0.00000000,0.01518001,-0.99988478,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[91.944,192.441,-2.737],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,0.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,5.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,6.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.461,195.051,15.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_456()
    MoveL [[48.493,152.774,6.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.493,152.774,5.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.493,152.774,0.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.209,154.600,-2.045],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.925,156.425,-4.091],[0.00000000,0.19554908,-0.98069392,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[55.127,157.244,-5.000],[0.00000000,0.18926304,-0.98192642,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[56.629,158.268,-5.000],[0.00000000,0.18136659,-0.98341556,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[57.276,158.709,-5.000],[0.00000000,0.17756610,-0.98410888,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[60.628,160.993,-5.000],[0.00000000,0.16055019,-0.98702768,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.953,163.316,-5.000],[0.00000000,0.14487535,-0.98944991,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[64.242,163.518,-5.000],[0.00000000,0.14325160,-0.98968630,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[67.857,166.042,-5.000],[0.00000000,0.12520840,-0.99213046,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.446,168.602,-5.000],[0.00000000,0.10835662,-0.99411209,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[71.734,168.807,-5.000],[0.00000000,0.10679572,-0.99428098,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[75.612,171.572,-5.000],[0.00000000,0.08762649,-0.99615340,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.466,174.370,-5.000],[0.00000000,0.06949856,-0.99758205,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[79.752,174.578,-5.000],[0.00000000,0.06797723,-0.99768687,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[83.893,177.583,-5.000],[0.00000000,0.04750761,-0.99887088,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.011,180.619,-5.000],[0.00000000,0.02791379,-0.99961033,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[88.296,180.829,-5.000],[0.00000000,0.02640799,-0.99965125,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[92.700,184.075,-5.000],[0.00000000,0.00357888,-0.99999360,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.365,186.053,-5.000],[0.00000000,0.00408192,-0.99999167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.093,187.335,-3.655],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,0.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,5.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,6.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.788,190.821,15.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_457()
    MoveL [[52.033,150.159,6.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.033,150.159,5.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.033,150.159,0.000],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[54.135,151.572,-1.583],[0.00000000,0.19395168,-0.98101108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.237,152.984,-3.166],[0.00000000,0.17739952,-0.98413892,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[57.333,153.618,-3.957],[0.00000000,0.16304392,-0.98661881,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[58.430,154.252,-4.749],[0.00000000,0.14863747,-0.98889175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[58.778,154.454,-5.000],[0.00000000,0.14669809,-0.98918131,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[59.782,155.034,-5.000],[0.00000000,0.14109257,-0.98999641,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[63.326,157.084,-5.000],[0.00000000,0.12543048,-0.99210241,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.835,159.195,-5.000],[0.00000000,0.11110960,-0.99380816,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[67.136,159.376,-5.000],[0.00000000,0.10950120,-0.99398666,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[70.945,161.668,-5.000],[0.00000000,0.09262904,-0.99570069,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.720,164.016,-5.000],[0.00000000,0.07694731,-0.99703516,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[75.019,164.202,-5.000],[0.00000000,0.07540132,-0.99715327,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[79.093,166.736,-5.000],[0.00000000,0.05726043,-0.99835928,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.134,169.321,-5.000],[0.00000000,0.04015900,-0.99919330,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[83.431,169.511,-5.000],[0.00000000,0.03865237,-0.99925272,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[87.769,172.286,-5.000],[0.00000000,0.01909886,-0.99981760,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.075,175.109,-5.000],[0.00000000,0.00041883,-0.99999991,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[93.310,175.918,-5.000],[0.00000000,0.00583897,0.99998295,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[96.972,178.319,-5.000],[0.00000000,0.01016257,0.99994836,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.582,178.771,-5.000],[0.00000000,0.00763746,0.99997083,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[100.489,180.929,-2.737],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,0.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,5.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,6.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[104.006,183.539,15.000],[0.00000000,0.00440820,-0.99999028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_458()
    MoveL [[161.162,179.842,6.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.162,179.842,5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[161.162,179.842,0.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[165.337,174.565,-4.205],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[166.126,173.568,-5.000],[0.00000000,0.72280602,-0.69105098,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[166.597,172.973,-5.000],[0.00000000,0.72389326,-0.68991198,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[167.883,171.401,-5.000],[0.00000000,0.72679368,-0.68685584,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.170,169.830,-5.000],[0.00000000,0.73243671,-0.68083512,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.508,168.302,-5.000],[0.00000000,0.73802987,-0.67476804,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[170.530,168.277,-5.000],[0.00000000,0.73802987,-0.67476804,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[171.890,166.723,-5.000],[0.00000000,0.74341543,-0.66882995,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.300,165.215,-5.000],[0.00000000,0.74875321,-0.66284888,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[173.324,165.188,-5.000],[0.00000000,0.74875321,-0.66284888,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[174.758,163.653,-5.000],[0.00000000,0.75388446,-0.65700702,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.239,162.163,-5.000],[0.00000000,0.75897013,-0.65112544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[176.266,162.136,-5.000],[0.00000000,0.75897013,-0.65112544,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[177.774,160.619,-5.000],[0.00000000,0.76385196,-0.64539150,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.327,159.147,-5.000],[0.00000000,0.76869047,-0.63962095,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[179.357,159.120,-5.000],[0.00000000,0.76869047,-0.63962095,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[180.939,157.621,-5.000],[0.00000000,0.77332919,-0.63400471,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.565,156.168,-5.000],[0.00000000,0.77792687,-0.62835483,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[182.596,156.140,-5.000],[0.00000000,0.77792687,-0.62835483,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[184.253,154.659,-5.000],[0.00000000,0.78232990,-0.62286430,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.952,153.226,-5.000],[0.00000000,0.78669417,-0.61734292,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[185.986,153.197,-5.000],[0.00000000,0.78669417,-0.61734292,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[187.718,151.735,-5.000],[0.00000000,0.79086982,-0.61198442,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.489,150.321,-5.000],[0.00000000,0.79500897,-0.60659768,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[189.525,150.292,-5.000],[0.00000000,0.79500897,-0.60659768,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[191.333,148.849,-5.000],[0.00000000,0.80088044,-0.59882429,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.195,147.477,-5.000],[0.00000000,0.80667590,-0.59099407,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.174,146.019,-5.000],[0.00000000,0.80667590,-0.59099407,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.015,143.190,-5.000],[0.00000000,0.81380539,-0.58113750,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.989,140.550,-5.000],[0.00000000,0.82081445,-0.57119492,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[203.654,140.109,-5.000],[0.00000000,0.82081445,-0.57119492,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_4, tBrush \WObj:=wCanvas;
    MoveL [[207.302,137.686,-5.000],[0.00000000,0.82407998,-0.56647347,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.944,137.281,-5.000],[0.00000000,0.82464315,-0.56565332,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.005,135.347,-2.737],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,0.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,5.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,6.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.708,133.009,15.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_459()
    MoveL [[153.952,177.401,6.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.952,177.401,5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[153.952,177.401,0.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[158.916,171.127,-5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[159.640,170.212,-5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[160.975,168.525,-5.000],[0.00000000,0.72389210,-0.68991320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.338,166.861,-5.000],[0.00000000,0.72679137,-0.68685828,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.700,165.197,-5.000],[0.00000000,0.73243444,-0.68083757,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.117,163.579,-5.000],[0.00000000,0.73802763,-0.67477049,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[165.137,163.556,-5.000],[0.00000000,0.73802763,-0.67477049,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[166.574,161.915,-5.000],[0.00000000,0.74341323,-0.66883240,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.063,160.321,-5.000],[0.00000000,0.74875105,-0.66285131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[168.086,160.297,-5.000],[0.00000000,0.74875105,-0.66285131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[169.597,158.679,-5.000],[0.00000000,0.75388236,-0.65700943,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.157,157.108,-5.000],[0.00000000,0.75896808,-0.65112783,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[171.182,157.084,-5.000],[0.00000000,0.75896808,-0.65112783,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[172.767,155.489,-5.000],[0.00000000,0.76384998,-0.64539384,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.400,153.942,-5.000],[0.00000000,0.76868855,-0.63962325,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[174.427,153.917,-5.000],[0.00000000,0.76868855,-0.63962325,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[176.086,152.345,-5.000],[0.00000000,0.77332733,-0.63400697,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.791,150.822,-5.000],[0.00000000,0.77792508,-0.62835704,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[177.820,150.796,-5.000],[0.00000000,0.77792508,-0.62835704,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[179.554,149.247,-5.000],[0.00000000,0.78232818,-0.62286646,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.331,147.747,-5.000],[0.00000000,0.78669252,-0.61734502,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[181.362,147.721,-5.000],[0.00000000,0.78669252,-0.61734502,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[183.170,146.195,-5.000],[0.00000000,0.79086824,-0.61198646,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.018,144.718,-5.000],[0.00000000,0.79500745,-0.60659966,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[185.052,144.692,-5.000],[0.00000000,0.79500745,-0.60659966,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[186.934,143.189,-5.000],[0.00000000,0.80087702,-0.59882886,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.873,141.760,-5.000],[0.00000000,0.80667063,-0.59100127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.921,140.252,-5.000],[0.00000000,0.80667063,-0.59100127,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.908,137.315,-5.000],[0.00000000,0.81380060,-0.58114420,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.033,134.575,-5.000],[0.00000000,0.82081014,-0.57120112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[199.191,134.470,-5.000],[0.00000000,0.82081014,-0.57120112,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[203.475,131.625,-5.000],[0.00000000,0.82407784,-0.56647658,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.281,129.853,-5.000],[0.00000000,0.82617204,-0.56341792,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.823,128.879,-3.860],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,0.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,5.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,6.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[213.045,125.582,15.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_460()
    MoveL [[149.919,170.947,6.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.919,170.947,5.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.919,170.947,0.000],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.944,165.858,-4.055],[0.00000000,0.72097999,-0.69295588,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[154.882,164.673,-5.000],[0.00000000,0.72291950,-0.69093226,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[155.353,164.077,-5.000],[0.00000000,0.72389107,-0.68991428,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[156.792,162.321,-5.000],[0.00000000,0.72678931,-0.68686046,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.231,160.564,-5.000],[0.00000000,0.73243240,-0.68083976,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.727,158.855,-5.000],[0.00000000,0.73802561,-0.67477270,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[159.745,158.835,-5.000],[0.00000000,0.73802561,-0.67477270,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[161.258,157.106,-5.000],[0.00000000,0.74341125,-0.66883460,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.827,155.427,-5.000],[0.00000000,0.74874911,-0.66285351,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[162.847,155.405,-5.000],[0.00000000,0.74874911,-0.66285351,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[164.435,153.704,-5.000],[0.00000000,0.75388046,-0.65701161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.076,152.054,-5.000],[0.00000000,0.75896623,-0.65112999,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[166.098,152.032,-5.000],[0.00000000,0.75896623,-0.65112999,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[167.761,150.359,-5.000],[0.00000000,0.76384818,-0.64539597,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.473,148.737,-5.000],[0.00000000,0.76868680,-0.63962536,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[169.497,148.714,-5.000],[0.00000000,0.76868680,-0.63962536,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[171.234,147.069,-5.000],[0.00000000,0.77332564,-0.63400903,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.018,145.475,-5.000],[0.00000000,0.77792344,-0.62835907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[173.044,145.451,-5.000],[0.00000000,0.77792344,-0.62835907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[174.854,143.834,-5.000],[0.00000000,0.78232660,-0.62286844,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.709,142.268,-5.000],[0.00000000,0.78669100,-0.61734696,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[176.738,142.244,-5.000],[0.00000000,0.78669100,-0.61734696,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[178.622,140.654,-5.000],[0.00000000,0.79086678,-0.61198835,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.548,139.116,-5.000],[0.00000000,0.79500605,-0.60660150,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[180.579,139.091,-5.000],[0.00000000,0.79500605,-0.60660150,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[182.535,137.529,-5.000],[0.00000000,0.80087384,-0.59883310,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.552,136.043,-5.000],[0.00000000,0.80666573,-0.59100795,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.668,134.484,-5.000],[0.00000000,0.80666573,-0.59100795,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.801,131.440,-5.000],[0.00000000,0.81379614,-0.58115044,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.076,128.600,-5.000],[0.00000000,0.82080610,-0.57120692,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[195.999,127.987,-5.000],[0.00000000,0.82080610,-0.57120692,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[199.648,125.564,-5.000],[0.00000000,0.82407584,-0.56647949,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.289,125.159,-5.000],[0.00000000,0.82463973,-0.56565830,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[203.350,123.226,-2.737],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,0.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,5.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,6.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.053,120.887,15.000],[0.00000000,0.82731834,-0.56173335,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_461()
    MoveL [[199.498,139.689,6.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.498,139.689,5.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.498,139.689,0.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.292,144.063,-2.737],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.121,147.680,-5.000],[0.00000000,0.47356452,-0.88075913,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[199.085,148.438,-5.000],[0.00000000,0.47341509,-0.88083946,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[198.896,152.813,-5.000],[0.00000000,0.47255263,-0.88130245,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[198.857,153.709,-5.000],[0.00000000,0.47255263,-0.88130245,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[198.629,158.980,-5.000],[0.00000000,0.47094017,-0.88216515,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.439,164.253,-5.000],[0.00000000,0.46932614,-0.88302490,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.430,164.498,-5.000],[0.00000000,0.46932614,-0.88302490,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.232,170.017,-5.000],[0.00000000,0.46784648,-0.88380975,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.070,175.536,-5.000],[0.00000000,0.46636551,-0.88459212,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[198.063,175.782,-5.000],[0.00000000,0.46636551,-0.88459212,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[197.895,181.547,-5.000],[0.00000000,0.46500303,-0.88530909,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.761,187.313,-5.000],[0.00000000,0.46363945,-0.88602396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[197.718,189.191,-5.000],[0.00000000,0.46363945,-0.88602396,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[197.617,193.570,-5.000],[0.00000000,0.46299785,-0.88635940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.601,194.329,-5.000],[0.00000000,0.46288663,-0.88641749,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.528,197.948,-2.737],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,0.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,5.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,6.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.440,202.327,15.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_462()
    MoveL [[192.459,136.794,6.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.459,136.794,5.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.459,136.794,0.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.175,142.802,-3.759],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.082,144.785,-5.000],[0.00000000,0.47395453,-0.88054932,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.925,148.100,-5.000],[0.00000000,0.47341520,-0.88083940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.696,153.398,-5.000],[0.00000000,0.47255283,-0.88130235,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.466,158.697,-5.000],[0.00000000,0.47094035,-0.88216506,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.276,163.997,-5.000],[0.00000000,0.46932629,-0.88302482,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[191.267,164.240,-5.000],[0.00000000,0.46932629,-0.88302482,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[191.067,169.783,-5.000],[0.00000000,0.46784661,-0.88380968,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.905,175.328,-5.000],[0.00000000,0.46636563,-0.88459205,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[190.898,175.571,-5.000],[0.00000000,0.46636563,-0.88459205,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[190.729,181.359,-5.000],[0.00000000,0.46500314,-0.88530903,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.595,187.148,-5.000],[0.00000000,0.46363955,-0.88602391,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[190.581,187.767,-5.000],[0.00000000,0.46363955,-0.88602391,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[190.450,193.425,-5.000],[0.00000000,0.46299790,-0.88635938,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.383,196.743,-5.000],[0.00000000,0.46262155,-0.88655587,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.336,199.083,-3.537],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,0.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,5.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,6.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.221,204.741,15.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_463()
    MoveL [[185.178,139.013,6.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.178,139.013,5.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.178,139.013,0.000],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[184.971,143.387,-2.737],[0.00000000,0.47427711,-0.88037561,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.801,147.004,-5.000],[0.00000000,0.47356468,-0.88075904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.765,147.762,-5.000],[0.00000000,0.47341529,-0.88083935,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.575,152.137,-5.000],[0.00000000,0.47255303,-0.88130224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[184.534,153.088,-5.000],[0.00000000,0.47255303,-0.88130224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[184.304,158.414,-5.000],[0.00000000,0.47094052,-0.88216496,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.112,163.741,-5.000],[0.00000000,0.46932644,-0.88302474,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[184.103,163.982,-5.000],[0.00000000,0.46932644,-0.88302474,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[183.903,169.550,-5.000],[0.00000000,0.46784675,-0.88380961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.740,175.120,-5.000],[0.00000000,0.46636574,-0.88459199,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[183.733,175.361,-5.000],[0.00000000,0.46636574,-0.88459199,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[183.563,181.172,-5.000],[0.00000000,0.46500324,-0.88530898,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.429,186.984,-5.000],[0.00000000,0.46363964,-0.88602386,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[183.384,188.902,-5.000],[0.00000000,0.46363964,-0.88602386,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[183.283,193.280,-5.000],[0.00000000,0.46299795,-0.88635935,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.268,194.039,-5.000],[0.00000000,0.46288671,-0.88641745,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.195,197.659,-2.737],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,0.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,5.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,6.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.106,202.037,15.000],[0.00000000,0.46235601,-0.88669438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_464()
    MoveL [[155.145,187.195,6.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.145,187.195,5.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[155.145,187.195,0.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.445,191.231,-2.737],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.039,194.567,-5.000],[0.00000000,0.60947930,-0.79280199,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[151.744,195.267,-5.000],[0.00000000,0.60706002,-0.79465598,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[150.332,199.412,-5.000],[0.00000000,0.60973250,-0.79260727,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[150.146,199.956,-5.000],[0.00000000,0.61187563,-0.79095399,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[148.548,204.646,-5.000],[0.00000000,0.62730428,-0.77877425,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.012,209.356,-5.000],[0.00000000,0.64100168,-0.76753947,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[146.913,209.658,-5.000],[0.00000000,0.64202280,-0.76668554,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[145.278,214.671,-5.000],[0.00000000,0.65642166,-0.75439420,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.701,219.702,-5.000],[0.00000000,0.66934838,-0.74294869,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[143.605,220.008,-5.000],[0.00000000,0.67025242,-0.74213320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[141.932,225.346,-5.000],[0.00000000,0.68381845,-0.72965220,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.313,230.701,-5.000],[0.00000000,0.69610835,-0.71793674,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[140.219,231.012,-5.000],[0.00000000,0.69691559,-0.71715317,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[138.506,236.677,-5.000],[0.00000000,0.70978391,-0.70441948,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.877,242.249,-5.000],[0.00000000,0.72130843,-0.69261399,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[136.845,242.358,-4.929],[0.00000000,0.72152962,-0.69238357,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[135.185,248.036,-1.232],[0.00000000,0.73448146,-0.67862875,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[135.000,248.666,-0.821],[0.00000000,0.74721718,-0.66457993,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[134.774,249.283,-0.411],[0.00000000,0.75832418,-0.65187762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,0.000],[0.00000000,0.75832418,-0.65187762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,5.000],[0.00000000,0.75832418,-0.65187762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,6.000],[0.00000000,0.75832418,-0.65187762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.547,249.900,15.000],[0.00000000,0.75832418,-0.65187762,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_465()
    MoveL [[162.745,187.620,6.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.745,187.620,5.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[162.745,187.620,0.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.246,193.550,-4.022],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[159.638,194.992,-5.000],[0.00000000,0.62035696,-0.78431961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[158.350,198.050,-5.000],[0.00000000,0.61911674,-0.78529897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.496,202.568,-5.000],[0.00000000,0.63572962,-0.77191181,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.642,207.085,-5.000],[0.00000000,0.65007994,-0.75986582,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.864,211.633,-5.000],[0.00000000,0.66269734,-0.74888733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[152.743,211.941,-5.000],[0.00000000,0.66374574,-0.74795828,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[150.845,216.798,-5.000],[0.00000000,0.67717922,-0.73581812,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.019,221.682,-5.000],[0.00000000,0.68914785,-0.72462075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[148.902,221.993,-5.000],[0.00000000,0.69006610,-0.72374635,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[146.960,227.188,-5.000],[0.00000000,0.70276223,-0.71142480,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.086,232.408,-5.000],[0.00000000,0.71419471,-0.69994708,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[144.973,232.721,-5.000],[0.00000000,0.71500781,-0.69911646,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[142.987,238.255,-5.000],[0.00000000,0.72754195,-0.68606319,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.560,242.346,-5.000],[0.00000000,0.73605636,-0.67692025,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[141.050,243.807,-4.033],[0.00000000,0.73905069,-0.67364982,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,0.000],[0.00000000,0.75294458,-0.65808393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,5.000],[0.00000000,0.75294458,-0.65808393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,6.000],[0.00000000,0.75294458,-0.65808393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.925,249.900,15.000],[0.00000000,0.75294458,-0.65808393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_466()
    MoveL [[168.357,192.762,6.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.357,192.762,5.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[168.357,192.762,0.000],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[166.656,196.798,-2.737],[0.00000000,0.62094135,-0.78385703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.250,200.134,-5.000],[0.00000000,0.62953946,-0.77696851,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[164.956,200.833,-5.000],[0.00000000,0.63133228,-0.77551244,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[163.999,202.803,-5.000],[0.00000000,0.64479502,-0.76435554,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.043,204.773,-5.000],[0.00000000,0.65793965,-0.75307066,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[162.845,205.179,-5.000],[0.00000000,0.65957888,-0.75163535,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[160.735,209.525,-5.000],[0.00000000,0.67277804,-0.73984438,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.716,213.913,-5.000],[0.00000000,0.68425671,-0.72924122,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[158.573,214.225,-5.000],[0.00000000,0.68532217,-0.72824002,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[156.411,218.925,-5.000],[0.00000000,0.69774649,-0.71634477,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.336,223.664,-5.000],[0.00000000,0.70872386,-0.70548600,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[154.200,223.977,-5.000],[0.00000000,0.70964840,-0.70455599,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[151.988,229.029,-5.000],[0.00000000,0.72144924,-0.69246732,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.859,234.117,-5.000],[0.00000000,0.73200699,-0.68129712,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[149.563,234.823,-5.000],[0.00000000,0.73382973,-0.67933345,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.467,239.833,-5.000],[0.00000000,0.74466925,-0.66743368,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.391,242.486,-5.000],[0.00000000,0.74994437,-0.66150090,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.426,244.867,-3.395],[0.00000000,0.75461069,-0.65617277,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,0.000],[0.00000000,0.76607364,-0.64275281,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,5.000],[0.00000000,0.76607364,-0.64275281,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,6.000],[0.00000000,0.76607364,-0.64275281,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.385,249.900,15.000],[0.00000000,0.76607364,-0.64275281,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_467()
    MoveL [[127.579,234.436,6.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.579,234.436,5.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.579,234.436,0.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.664,234.636,-1.827],[0.00000000,0.96186648,-0.27351944,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.748,234.837,-3.653],[0.00000000,0.96156753,-0.27456855,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.599,234.994,-5.000],[0.00000000,0.96134636,-0.27534191,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[118.833,235.050,-5.000],[0.00000000,0.96126744,-0.27561734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[118.450,235.078,-5.000],[0.00000000,0.96126744,-0.27561734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[115.153,235.319,-5.000],[0.00000000,0.96073755,-0.27745874,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.857,235.585,-5.000],[0.00000000,0.96020414,-0.27929913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[111.569,235.608,-5.000],[0.00000000,0.96020414,-0.27929913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[107.984,235.898,-5.000],[0.00000000,0.95974820,-0.28086188,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.402,236.211,-5.000],[0.00000000,0.95928971,-0.28242389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[104.113,236.236,-5.000],[0.00000000,0.95928971,-0.28242389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[100.242,236.575,-5.000],[0.00000000,0.95889336,-0.28376668,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.372,236.935,-5.000],[0.00000000,0.95849513,-0.28510891,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[96.083,236.962,-5.000],[0.00000000,0.95849513,-0.28510891,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[91.924,237.348,-5.000],[0.00000000,0.95814748,-0.28627504,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[87.767,237.756,-5.000],[0.00000000,0.95779842,-0.28744075,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[85.940,237.934,-5.000],[0.00000000,0.95779842,-0.28744075,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[85.176,238.009,-5.000],[0.00000000,0.95775684,-0.28757925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[83.031,238.219,-3.653],[0.00000000,0.95764001,-0.28796807,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.123,238.511,-1.827],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,0.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,5.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,6.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.216,238.802,15.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_468()
    MoveL [[127.983,240.313,6.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.983,240.313,5.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.983,240.313,0.000],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[125.068,240.513,-1.827],[0.00000000,0.96186648,-0.27351944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.152,240.713,-3.653],[0.00000000,0.96156743,-0.27456888,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.003,240.871,-5.000],[0.00000000,0.96134620,-0.27534249,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[119.237,240.927,-5.000],[0.00000000,0.96126725,-0.27561800,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[118.879,240.953,-5.000],[0.00000000,0.96126725,-0.27561800,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[115.606,241.192,-5.000],[0.00000000,0.96073740,-0.27745927,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[112.335,241.456,-5.000],[0.00000000,0.96020403,-0.27929953,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[112.042,241.480,-5.000],[0.00000000,0.96020403,-0.27929953,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[108.479,241.768,-5.000],[0.00000000,0.95974810,-0.28086221,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.917,242.079,-5.000],[0.00000000,0.95928964,-0.28242414,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[104.625,242.105,-5.000],[0.00000000,0.95928964,-0.28242414,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[100.772,242.441,-5.000],[0.00000000,0.95889330,-0.28376688,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.920,242.800,-5.000],[0.00000000,0.95849508,-0.28510907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[96.628,242.827,-5.000],[0.00000000,0.95849508,-0.28510907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[92.485,243.212,-5.000],[0.00000000,0.95814744,-0.28627517,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.343,243.618,-5.000],[0.00000000,0.95779839,-0.28744085,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[86.527,243.796,-5.000],[0.00000000,0.95779839,-0.28744085,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[85.763,243.871,-5.000],[0.00000000,0.95775682,-0.28757935,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[83.619,244.081,-3.653],[0.00000000,0.95763999,-0.28796813,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.711,244.372,-1.827],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,0.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,5.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,6.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.803,244.663,15.000],[0.00000000,0.95748131,-0.28849532,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_469()
    MoveL [[103.966,238.812,6.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.966,238.812,5.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.966,238.812,0.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[100.526,236.103,-2.737],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.681,233.863,-5.000],[0.00000000,0.99981810,0.01907258,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.085,233.393,-5.000],[0.00000000,0.99981649,0.01915676,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[93.649,230.677,-5.000],[0.00000000,0.99980707,0.01964249,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[92.453,229.731,-5.000],[0.00000000,0.99980707,0.01964249,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[88.433,226.554,-5.000],[0.00000000,0.99978523,0.02072409,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.428,223.359,-5.000],[0.00000000,0.99976223,0.02180566,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[84.122,223.115,-5.000],[0.00000000,0.99976223,0.02180566,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[80.422,220.163,-5.000],[0.00000000,0.99973399,0.02306389,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.737,217.194,-5.000],[0.00000000,0.99970417,0.02432208,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[76.433,216.948,-5.000],[0.00000000,0.99970417,0.02432208,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[73.052,214.224,-5.000],[0.00000000,0.99966702,0.02580395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.689,211.480,-5.000],[0.00000000,0.99962767,0.02728577,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.325,208.736,-5.000],[0.00000000,0.99960427,0.02813027,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[65.738,208.254,-5.000],[0.00000000,0.99960010,0.02827792,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[62.970,205.980,-2.761],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,0.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,5.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,6.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[59.556,203.176,15.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_470()
    MoveL [[101.542,246.027,6.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.542,246.027,5.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[101.542,246.027,0.000],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[96.994,242.445,-3.619],[0.00000000,0.99982568,0.01867102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.257,241.078,-5.000],[0.00000000,0.99982204,0.01886524,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.650,239.025,-5.000],[0.00000000,0.99981649,0.01915681,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.313,235.596,-5.000],[0.00000000,0.99980707,0.01964258,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[88.008,235.355,-5.000],[0.00000000,0.99980707,0.01964258,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[83.976,232.167,-5.000],[0.00000000,0.99978523,0.02072421,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.957,228.962,-5.000],[0.00000000,0.99976223,0.02180580,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[79.654,228.720,-5.000],[0.00000000,0.99976223,0.02180580,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[75.939,225.757,-5.000],[0.00000000,0.99973399,0.02306408,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.239,222.774,-5.000],[0.00000000,0.99970417,0.02432231,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[71.937,222.531,-5.000],[0.00000000,0.99970417,0.02432231,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[68.539,219.792,-5.000],[0.00000000,0.99966701,0.02580426,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.157,217.034,-5.000],[0.00000000,0.99962766,0.02728615,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.775,214.275,-5.000],[0.00000000,0.99960426,0.02813046,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.211,212.169,-5.000],[0.00000000,0.99958599,0.02877240,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[58.403,211.505,-4.346],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,0.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,5.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,6.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[53.029,207.091,15.000],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_471()
    MoveL [[95.001,249.900,6.000],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.001,249.900,5.000],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.001,249.900,0.000],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.608,247.278,-2.680],[0.00000000,0.99990072,0.01409060,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.670,245.008,-5.000],[0.00000000,0.99986396,0.01649427,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[88.215,244.657,-5.000],[0.00000000,0.99985775,0.01686670,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[84.852,241.998,-5.000],[0.00000000,0.99980706,0.01964268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[83.564,240.980,-5.000],[0.00000000,0.99980706,0.01964268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[79.519,237.781,-5.000],[0.00000000,0.99978523,0.02072432,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.487,234.565,-5.000],[0.00000000,0.99976222,0.02180595,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[75.186,234.325,-5.000],[0.00000000,0.99976222,0.02180595,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[71.455,231.350,-5.000],[0.00000000,0.99973398,0.02306426,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.740,228.355,-5.000],[0.00000000,0.99970416,0.02432254,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[67.441,228.114,-5.000],[0.00000000,0.99970416,0.02432254,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[64.025,225.361,-5.000],[0.00000000,0.99966701,0.02580456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.625,222.588,-5.000],[0.00000000,0.99962765,0.02728653,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[60.619,222.583,-5.000],[0.00000000,0.99962765,0.02728653,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[57.225,219.814,-5.000],[0.00000000,0.99960425,0.02813065,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[56.639,219.332,-5.000],[0.00000000,0.99960013,0.02827694,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.841,217.034,-2.737],[0.00000000,0.99958014,0.02897475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[53.017,212.746,-5.000],[0.00000000,0.74656715,0.66531008,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.568,218.224,-5.000],[0.00000000,0.73274935,0.68049863,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.309,223.782,-5.000],[0.00000000,0.71948067,0.69451246,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.998,227.006,-5.000],[0.00000000,0.70837580,0.70583548,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.739,232.565,-5.000],[0.00000000,0.69512891,0.71888511,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.665,238.195,-5.000],[0.00000000,0.68228706,0.73108438,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.095,242.458,-5.000],[0.00000000,0.66796246,0.74419497,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[65.811,202.796,-3.537],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.679,204.845,-5.000],[0.00000000,0.75117351,0.66010480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.075,207.750,-5.000],[0.00000000,0.75292083,0.65811110,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.429,212.753,-5.000],[0.00000000,0.73615199,0.67681626,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.869,215.703,-5.000],[0.00000000,0.72457040,0.68920079,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.064,221.007,-5.000],[0.00000000,0.71004660,0.70415469,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.448,226.406,-5.000],[0.00000000,0.69619072,0.71785687,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.030,229.332,-5.000],[0.00000000,0.68531728,0.72824462,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.414,234.732,-5.000],[0.00000000,0.67153359,0.74097411,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.983,240.217,-5.000],[0.00000000,0.65825021,0.75279921,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.930,242.595,-5.000],[0.00000000,0.64972271,0.76017130,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.636,245.514,-3.004],[0.00000000,0.63920963,0.76903254,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.343,248.433,-1.009],[0.00000000,0.62864514,0.77769228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[43.125,248.925,-0.673],[0.00000000,0.62302337,0.78220322,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[42.897,249.413,-0.336],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,0.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,5.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,6.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.670,249.900,15.000],[0.00000000,0.61917203,0.78525537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_474()
    MoveL [[73.584,203.548,6.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.584,203.548,5.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.584,203.548,0.000],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[71.467,207.381,-2.737],[0.00000000,0.74993771,0.66150845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.717,210.551,-5.000],[0.00000000,0.74305104,0.66923476,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[69.350,211.215,-5.000],[0.00000000,0.74159723,0.67084540,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[68.197,213.077,-5.000],[0.00000000,0.72937980,0.68410899,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.044,214.938,-5.000],[0.00000000,0.71705704,0.69701449,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.720,218.689,-5.000],[0.00000000,0.70096313,0.71319751,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.560,223.789,-5.000],[0.00000000,0.68588438,0.72771053,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.590,229.002,-5.000],[0.00000000,0.67159974,0.74091415,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.060,231.685,-5.000],[0.00000000,0.66083170,0.75053412,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.089,236.898,-5.000],[0.00000000,0.64606446,0.76328285,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.288,242.204,-5.000],[0.00000000,0.63175643,0.77516696,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[50.961,242.825,-5.000],[0.00000000,0.62935595,0.77711717,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[49.093,246.363,-2.500],[0.00000000,0.61564464,0.78802391,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,0.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,5.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,6.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.226,249.900,15.000],[0.00000000,0.60186406,0.79859855,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_475()
    MoveL [[50.901,249.900,6.000],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.901,249.900,5.000],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.901,249.900,0.000],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.014,248.664,-1.040],[0.00000000,0.61438846,0.78900369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[53.127,247.427,-2.080],[0.00000000,0.62083617,0.78394033,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[54.199,246.155,-3.119],[0.00000000,0.62724216,0.77882429,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[56.138,243.854,-5.000],[0.00000000,0.62724216,0.77882429,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[56.466,243.465,-5.000],[0.00000000,0.62724216,0.77882429,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[59.330,240.067,-5.000],[0.00000000,0.63299104,0.77415912,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.092,236.585,-5.000],[0.00000000,0.63870523,0.76945151,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[62.317,236.301,-5.000],[0.00000000,0.63870523,0.76945151,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[64.855,233.103,-5.000],[0.00000000,0.64543433,0.76381576,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.278,229.817,-5.000],[0.00000000,0.65211371,0.75812117,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[67.488,229.533,-5.000],[0.00000000,0.65211371,0.75812117,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[69.702,226.532,-5.000],[0.00000000,0.66007077,0.75120342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.787,223.440,-5.000],[0.00000000,0.66795446,0.74420215,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.902,221.787,-5.000],[0.00000000,0.66795446,0.74420215,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[73.873,220.348,-5.000],[0.00000000,0.67490510,0.73790454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[74.789,218.873,-5.000],[0.00000000,0.68179636,0.73154201,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[74.833,218.802,-5.000],[0.00000000,0.68179636,0.73154201,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[75.705,217.399,-5.000],[0.00000000,0.68698772,0.72666903,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[76.283,216.405,-5.000],[0.00000000,0.69057964,0.72325636,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[76.536,215.971,-4.686],[0.00000000,0.69214425,0.72175920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[77.368,214.543,-3.653],[0.00000000,0.69492214,0.71908499,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[78.177,213.102,-2.620],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,0.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,5.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,6.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.231,209.447,15.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_476()
    MoveL [[44.848,247.992,6.000],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.848,247.992,5.000],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.848,247.992,0.000],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.760,245.782,-1.827],[0.00000000,0.62211818,0.78292335,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.673,243.573,-3.653],[0.00000000,0.62468176,0.78087944,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.062,241.925,-5.000],[0.00000000,0.62656773,0.77936697,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[50.556,241.338,-5.000],[0.00000000,0.62723862,0.77882714,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[51.969,239.661,-5.000],[0.00000000,0.62723862,0.77882714,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.772,236.335,-5.000],[0.00000000,0.63298643,0.77416289,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.476,232.927,-5.000],[0.00000000,0.63869956,0.76945622,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[57.712,232.630,-5.000],[0.00000000,0.63869956,0.76945622,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[60.179,229.520,-5.000],[0.00000000,0.64542681,0.76382212,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.536,226.325,-5.000],[0.00000000,0.65210436,0.75812921,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[62.759,226.022,-5.000],[0.00000000,0.65210436,0.75812921,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[64.892,223.131,-5.000],[0.00000000,0.66005809,0.75121456,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.901,220.152,-5.000],[0.00000000,0.66793851,0.74421647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[67.984,218.547,-5.000],[0.00000000,0.66793851,0.74421647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[68.910,217.174,-5.000],[0.00000000,0.67489413,0.73791457,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[69.784,215.767,-5.000],[0.00000000,0.68179030,0.73154766,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[69.833,215.688,-5.000],[0.00000000,0.68179030,0.73154766,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[70.658,214.360,-5.000],[0.00000000,0.68698062,0.72667573,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[71.148,213.519,-5.000],[0.00000000,0.69019170,0.72362657,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[71.445,213.009,-4.631],[0.00000000,0.69213614,0.72176698,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[72.232,211.657,-3.653],[0.00000000,0.69491810,0.71908889,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[72.998,210.294,-2.676],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,0.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,5.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,6.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[75.096,206.561,15.000],[0.00000000,0.69768970,0.71640009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_477()
    MoveL [[62.120,197.075,6.000],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.120,197.075,5.000],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.120,197.075,0.000],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[66.223,195.550,-2.736],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[67.599,195.039,-3.653],[0.00000000,0.41190246,0.91122794,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[68.967,194.506,-4.571],[0.00000000,0.41550141,0.90959254,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[69.034,194.480,-4.615],[0.00000000,0.41550141,0.90959254,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[69.607,194.257,-5.000],[0.00000000,0.41889106,0.90803650,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[70.335,193.973,-5.000],[0.00000000,0.42318642,0.90604263,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[71.618,193.422,-5.000],[0.00000000,0.43084111,0.90242780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[71.683,193.395,-5.000],[0.00000000,0.43084111,0.90242780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[72.902,192.872,-5.000],[0.00000000,0.43919266,0.89839290,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[74.100,192.304,-5.000],[0.00000000,0.44750642,0.89428072,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[74.162,192.274,-5.000],[0.00000000,0.44750642,0.89428072,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[75.299,191.736,-5.000],[0.00000000,0.45658471,0.88967994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[76.412,191.152,-5.000],[0.00000000,0.46561571,0.88498701,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[76.472,191.121,-5.000],[0.00000000,0.46561571,0.88498701,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[77.526,190.568,-5.000],[0.00000000,0.47547992,0.87972657,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[78.554,189.968,-5.000],[0.00000000,0.48528471,0.87435619,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[78.610,189.935,-5.000],[0.00000000,0.48528471,0.87435619,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[79.583,189.368,-5.000],[0.00000000,0.49598896,0.86832883,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[80.526,188.754,-5.000],[0.00000000,0.50661835,0.86217043,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[81.017,188.434,-5.000],[0.00000000,0.50661835,0.86217043,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[81.469,188.140,-5.000],[0.00000000,0.51522354,0.85705583,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[81.909,187.828,-5.000],[0.00000000,0.52377710,0.85185536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[81.922,187.819,-5.000],[0.00000000,0.52377710,0.85185536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[82.349,187.516,-5.000],[0.00000000,0.52978422,0.84813247,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[82.768,187.201,-5.000],[0.00000000,0.53576488,0.84436721,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[82.780,187.192,-5.000],[0.00000000,0.53576488,0.84436721,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[83.187,186.885,-5.000],[0.00000000,0.54199807,0.84037973,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[83.585,186.567,-5.000],[0.00000000,0.54820159,0.83634623,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[83.596,186.558,-5.000],[0.00000000,0.54820159,0.83634623,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[83.982,186.249,-5.000],[0.00000000,0.55466003,0.83207707,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[84.359,185.927,-5.000],[0.00000000,0.56108523,0.82775804,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[84.370,185.919,-5.000],[0.00000000,0.56108523,0.82775804,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[84.736,185.606,-5.000],[0.00000000,0.56776564,0.82319024,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[85.092,185.282,-5.000],[0.00000000,0.57440887,0.81856854,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.102,185.273,-5.000],[0.00000000,0.57440887,0.81856854,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.448,184.958,-5.000],[0.00000000,0.58130509,0.81368568,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[85.783,184.632,-5.000],[0.00000000,0.58815981,0.80874473,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.792,184.623,-5.000],[0.00000000,0.58815981,0.80874473,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.862,184.555,-5.000],[0.00000000,0.58968977,0.80762985,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[86.118,184.305,-4.777],[0.00000000,0.59526240,0.80353137,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[86.433,183.976,-4.492],[0.00000000,0.60231879,0.79825565,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[86.442,183.968,-4.484],[0.00000000,0.60231879,0.79825565,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[86.748,183.648,-4.207],[0.00000000,0.60961463,0.79269793,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[87.043,183.316,-3.930],[0.00000000,0.61685919,0.78707353,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[87.337,182.985,-3.653],[0.00000000,0.62057193,0.78414952,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[87.626,182.648,-3.376],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,0.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,5.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,6.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.138,178.544,15.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_478()
    MoveL [[64.172,202.596,6.000],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.172,202.596,5.000],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.172,202.596,0.000],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.185,201.105,-2.676],[0.00000000,0.40829707,0.91284911,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[69.651,200.561,-3.653],[0.00000000,0.41190766,0.91122559,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[71.107,199.993,-4.630],[0.00000000,0.41551179,0.90958779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[71.166,199.971,-4.669],[0.00000000,0.41551179,0.90958779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[71.659,199.779,-5.000],[0.00000000,0.41822423,0.90834382,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[72.564,199.426,-5.000],[0.00000000,0.42319820,0.90603713,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[73.943,198.834,-5.000],[0.00000000,0.43085428,0.90242151,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[73.999,198.810,-5.000],[0.00000000,0.43085428,0.90242151,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[75.323,198.242,-5.000],[0.00000000,0.43920761,0.89838559,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[76.625,197.625,-5.000],[0.00000000,0.44752314,0.89427235,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[76.677,197.600,-5.000],[0.00000000,0.44752314,0.89427235,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[77.926,197.008,-5.000],[0.00000000,0.45660366,0.88967022,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[79.151,196.366,-5.000],[0.00000000,0.46563685,0.88497589,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[79.199,196.340,-5.000],[0.00000000,0.46563685,0.88497589,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[80.376,195.723,-5.000],[0.00000000,0.47550380,0.87971367,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[81.524,195.054,-5.000],[0.00000000,0.48531129,0.87434144,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[81.568,195.028,-5.000],[0.00000000,0.48531129,0.87434144,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[82.671,194.384,-5.000],[0.00000000,0.49601880,0.86831178,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[83.742,193.687,-5.000],[0.00000000,0.50665141,0.86215100,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[84.292,193.329,-5.000],[0.00000000,0.50665141,0.86215100,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[84.812,192.990,-5.000],[0.00000000,0.51524482,0.85704304,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[85.318,192.631,-5.000],[0.00000000,0.52378674,0.85184943,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.328,192.625,-5.000],[0.00000000,0.52378674,0.85184943,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[85.825,192.272,-5.000],[0.00000000,0.52979435,0.84812614,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[86.312,191.905,-5.000],[0.00000000,0.53577549,0.84436048,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[86.320,191.899,-5.000],[0.00000000,0.53577549,0.84436048,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[86.798,191.539,-5.000],[0.00000000,0.54200918,0.84037256,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[87.266,191.165,-5.000],[0.00000000,0.54821319,0.83633863,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[87.274,191.158,-5.000],[0.00000000,0.54821319,0.83633863,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[87.733,190.791,-5.000],[0.00000000,0.55467214,0.83206900,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[88.181,190.409,-5.000],[0.00000000,0.56109783,0.82774950,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[88.188,190.403,-5.000],[0.00000000,0.56109783,0.82774950,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[88.629,190.027,-5.000],[0.00000000,0.56777872,0.82318122,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[89.057,189.638,-5.000],[0.00000000,0.57442242,0.81855903,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[89.063,189.632,-5.000],[0.00000000,0.57442242,0.81855903,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[89.485,189.248,-5.000],[0.00000000,0.58131909,0.81367568,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[89.893,188.851,-5.000],[0.00000000,0.58817425,0.80873423,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[89.899,188.845,-5.000],[0.00000000,0.58817425,0.80873423,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[90.301,188.453,-5.000],[0.00000000,0.59527722,0.80352040,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[90.353,188.400,-5.000],[0.00000000,0.59621866,0.80282209,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[90.689,188.048,-4.696],[0.00000000,0.60233398,0.79824419,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[90.694,188.042,-4.691],[0.00000000,0.60233398,0.79824419,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[91.077,187.642,-4.345],[0.00000000,0.60963010,0.79268603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[91.445,187.229,-3.999],[0.00000000,0.61687494,0.78706119,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[91.813,186.815,-3.653],[0.00000000,0.62057978,0.78414332,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[92.173,186.395,-3.307],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,0.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,5.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,6.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.613,182.374,15.000],[0.00000000,0.62427081,0.78120801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_479()
    MoveL [[82.740,178.161,6.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.740,178.161,5.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.740,178.161,0.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[81.772,180.918,-1.827],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.804,183.676,-3.653],[0.00000000,0.75961340,0.65037488,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.118,185.718,-5.000],[0.00000000,0.76124026,0.64846994,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[79.873,186.446,-5.000],[0.00000000,0.76181858,0.64779043,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[79.827,186.583,-5.000],[0.00000000,0.76181858,0.64779043,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[78.851,189.491,-5.000],[0.00000000,0.76611151,0.64270767,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.952,192.424,-5.000],[0.00000000,0.77037053,0.63759646,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[77.938,192.467,-5.000],[0.00000000,0.77037053,0.63759646,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[77.026,195.443,-5.000],[0.00000000,0.77647210,0.63015163,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.229,198.452,-5.000],[0.00000000,0.78250172,0.62264842,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.300,201.959,-5.000],[0.00000000,0.78250172,0.62264842,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.764,207.759,-5.000],[0.00000000,0.79002233,0.61307806,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.512,213.627,-5.000],[0.00000000,0.79742590,0.60341688,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.629,217.764,-5.000],[0.00000000,0.79742590,0.60341688,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[71.469,218.515,-5.000],[0.00000000,0.79834491,0.60220047,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[71.019,220.623,-3.653],[0.00000000,0.80091508,0.59877795,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.476,223.494,-1.827],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,0.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,5.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,6.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.932,226.366,15.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_480()
    MoveL [[77.182,176.209,6.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.182,176.209,5.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[77.182,176.209,0.000],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[76.214,178.967,-1.827],[0.00000000,0.75739944,0.65295183,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[75.246,181.724,-3.653],[0.00000000,0.75961300,0.65037534,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.560,183.767,-5.000],[0.00000000,0.76123958,0.64847074,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[74.315,184.495,-5.000],[0.00000000,0.76181780,0.64779135,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[74.244,184.707,-5.000],[0.00000000,0.76181780,0.64779135,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[73.242,187.690,-5.000],[0.00000000,0.76611075,0.64270857,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.320,190.699,-5.000],[0.00000000,0.77036979,0.63759735,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[72.307,190.740,-5.000],[0.00000000,0.77036979,0.63759735,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[71.372,193.790,-5.000],[0.00000000,0.77647037,0.63015377,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.555,196.874,-5.000],[0.00000000,0.78249902,0.62265182,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.571,200.592,-5.000],[0.00000000,0.78249902,0.62265182,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.034,206.392,-5.000],[0.00000000,0.79001981,0.61308132,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.782,212.259,-5.000],[0.00000000,0.79742355,0.60341998,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.841,216.669,-5.000],[0.00000000,0.79742355,0.60341998,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[65.681,217.420,-5.000],[0.00000000,0.79834287,0.60220317,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[65.231,219.527,-3.653],[0.00000000,0.80091391,0.59877951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.688,222.399,-1.827],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,0.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,5.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,6.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[64.144,225.270,15.000],[0.00000000,0.80437727,0.59411885,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_481()
    MoveL [[56.529,225.154,6.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.529,225.154,5.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.529,225.154,0.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.003,222.279,-1.827],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.478,219.405,-3.653],[0.00000000,0.90201581,0.43170301,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.040,217.294,-5.000],[0.00000000,0.90388270,0.42778040,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.885,216.543,-5.000],[0.00000000,0.90454355,0.42638125,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[54.795,216.113,-5.000],[0.00000000,0.90454355,0.42638125,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[54.113,212.821,-5.000],[0.00000000,0.90913692,0.41649738,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.288,209.562,-5.000],[0.00000000,0.91362229,0.40656403,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[53.242,209.379,-5.000],[0.00000000,0.91362229,0.40656403,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[52.371,205.938,-5.000],[0.00000000,0.91757813,0.39755549,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.365,202.533,-5.000],[0.00000000,0.92144516,0.38850846,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[51.310,202.348,-5.000],[0.00000000,0.92144516,0.38850846,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[50.249,198.757,-5.000],[0.00000000,0.92486623,0.38029258,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.061,195.207,-5.000],[0.00000000,0.92821406,0.37204659,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[48.675,194.052,-5.000],[0.00000000,0.92821406,0.37204659,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.431,193.324,-5.000],[0.00000000,0.92861717,0.37103929,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.748,191.281,-3.653],[0.00000000,0.92974305,0.36820898,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.775,188.525,-1.827],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,0.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,5.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,6.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.802,185.769,15.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_482()
    MoveL [[62.323,224.095,6.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.323,224.095,5.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.323,224.095,0.000],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.798,221.220,-1.827],[0.00000000,0.89945675,0.43700978,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.272,218.345,-3.653],[0.00000000,0.90201327,0.43170831,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.835,216.235,-5.000],[0.00000000,0.90387833,0.42778963,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[60.679,215.484,-5.000],[0.00000000,0.90453853,0.42639188,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[60.563,214.921,-5.000],[0.00000000,0.90453853,0.42639188,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_29, tBrush \WObj:=wCanvas;
    MoveL [[59.853,211.497,-5.000],[0.00000000,0.90913260,0.41650679,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.995,208.107,-5.000],[0.00000000,0.91361865,0.40657221,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[58.952,207.937,-5.000],[0.00000000,0.91361865,0.40657221,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[58.051,204.377,-5.000],[0.00000000,0.91757500,0.39756272,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.011,200.856,-5.000],[0.00000000,0.92144251,0.38851473,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[56.959,200.681,-5.000],[0.00000000,0.92144251,0.38851473,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[55.867,196.985,-5.000],[0.00000000,0.92486395,0.38029813,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.644,193.331,-5.000],[0.00000000,0.92821213,0.37205140,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[54.230,192.091,-5.000],[0.00000000,0.92821213,0.37205140,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.986,191.363,-5.000],[0.00000000,0.92861550,0.37104347,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.302,189.319,-3.653],[0.00000000,0.92974210,0.36821139,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.329,186.564,-1.827],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,0.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,5.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,6.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.356,183.808,15.000],[0.00000000,0.93125619,0.36436509,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_483()
    MoveL [[0.100,182.234,6.000],[0.00000000,0.66245892,0.74909824,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,182.234,5.000],[0.00000000,0.66245892,0.74909824,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,182.234,0.000],[0.00000000,0.66245892,0.74909824,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.553,181.624,-0.475],[0.00000000,0.65919892,0.75196860,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[1.005,181.013,-0.950],[0.00000000,0.64499498,0.76418681,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[1.492,180.430,-1.425],[0.00000000,0.63100301,0.77578038,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[3.051,178.564,-2.944],[0.00000000,0.62170919,0.78324816,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.096,176.114,-4.939],[0.00000000,0.60845351,0.79358952,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[5.159,176.040,-5.000],[0.00000000,0.60807930,0.79387629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[7.155,173.676,-5.000],[0.00000000,0.59623204,0.80281216,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[7.346,173.450,-5.000],[0.00000000,0.59520177,0.80357629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[9.595,170.786,-5.000],[0.00000000,0.58214274,0.81308661,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.857,168.132,-5.000],[0.00000000,0.57003333,0.82162157,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[12.050,167.905,-5.000],[0.00000000,0.56907637,0.82228467,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[14.506,165.024,-5.000],[0.00000000,0.55614640,0.83108434,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.972,162.152,-5.000],[0.00000000,0.54409159,0.83902583,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[17.167,161.924,-5.000],[0.00000000,0.54319788,0.83960470,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[19.829,158.825,-5.000],[0.00000000,0.53034298,0.84778318,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.501,155.734,-5.000],[0.00000000,0.51829765,0.85520029,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[23.648,154.407,-5.000],[0.00000000,0.51341599,0.85813986,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[23.911,154.103,-4.749],[0.00000000,0.51229606,0.85880891,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[25.567,152.187,-3.166],[0.00000000,0.51515984,0.85709412,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.133,150.196,-1.583],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,0.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,5.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,6.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.699,148.206,15.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_484()
    MoveL [[0.100,193.525,6.000],[0.00000000,0.72413953,0.68965350,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,193.525,5.000],[0.00000000,0.72413953,0.68965350,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,193.525,0.000],[0.00000000,0.72413953,0.68965350,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.477,191.427,-1.569],[0.00000000,0.71232586,0.70184890,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.855,189.328,-3.138],[0.00000000,0.69459412,0.71940184,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.302,187.277,-4.706],[0.00000000,0.67806426,0.73500262,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[4.493,187.006,-4.914],[0.00000000,0.67668069,0.73627661,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[4.573,186.893,-5.000],[0.00000000,0.67598133,0.73691875,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[6.131,184.684,-5.000],[0.00000000,0.66229327,0.74924470,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.800,182.385,-5.000],[0.00000000,0.64901161,0.76077850,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[7.979,182.138,-5.000],[0.00000000,0.64786479,0.76175535,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[9.828,179.593,-5.000],[0.00000000,0.63385580,0.77345125,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.705,177.068,-5.000],[0.00000000,0.62085579,0.78392479,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[11.887,176.823,-5.000],[0.00000000,0.61980751,0.78475388,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[13.946,174.053,-5.000],[0.00000000,0.60607764,0.79540549,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.031,171.303,-5.000],[0.00000000,0.59327330,0.80500111,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[16.215,171.060,-5.000],[0.00000000,0.59230643,0.80571279,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[18.484,168.066,-5.000],[0.00000000,0.57877723,0.81548570,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.778,165.091,-5.000],[0.00000000,0.56610117,0.82433577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[20.964,164.849,-5.000],[0.00000000,0.56520226,0.82495236,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[23.444,161.632,-5.000],[0.00000000,0.55180972,0.83397004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.946,158.432,-5.000],[0.00000000,0.53920701,0.84217326,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[26.809,157.328,-5.000],[0.00000000,0.53534995,0.84463035,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[27.929,155.896,-5.000],[0.00000000,0.52997686,0.84801210,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[28.825,154.750,-4.091],[0.00000000,0.52567054,0.85068824,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[30.849,152.178,-2.045],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,0.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,5.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,6.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.872,149.606,15.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_485()
    MoveL [[1.114,204.788,6.000],[0.00000000,0.72193536,0.69196050,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.114,204.788,5.000],[0.00000000,0.72193536,0.69196050,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.114,204.788,0.000],[0.00000000,0.72193536,0.69196050,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.592,199.562,-3.924],[0.00000000,0.72193536,0.69196050,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.547,198.129,-5.000],[0.00000000,0.73112012,0.68224876,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[5.967,197.497,-5.000],[0.00000000,0.73512717,0.67792923,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[7.179,195.332,-5.000],[0.00000000,0.73667078,0.67625156,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.391,193.167,-5.000],[0.00000000,0.72070052,0.69324653,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.660,191.036,-5.000],[0.00000000,0.70588353,0.70832792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[9.824,190.761,-5.000],[0.00000000,0.70457994,0.70962463,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[11.256,188.355,-5.000],[0.00000000,0.68928787,0.72448756,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.741,185.981,-5.000],[0.00000000,0.67504709,0.73777464,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[12.908,185.713,-5.000],[0.00000000,0.67388351,0.73883761,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[14.560,183.071,-5.000],[0.00000000,0.65909805,0.75205702,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.257,180.458,-5.000],[0.00000000,0.64527580,0.76394969,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[16.428,180.196,-5.000],[0.00000000,0.64422079,0.76483958,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[18.296,177.321,-5.000],[0.00000000,0.62981464,0.77674547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.206,174.473,-5.000],[0.00000000,0.61629543,0.78751504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[20.380,174.215,-5.000],[0.00000000,0.61532712,0.78827187,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[22.463,171.109,-5.000],[0.00000000,0.60120197,0.79909711,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.586,168.030,-5.000],[0.00000000,0.58789728,0.80893559,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[24.761,167.774,-5.000],[0.00000000,0.58699973,0.80958713,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[27.059,164.439,-5.000],[0.00000000,0.57307688,0.81950161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.393,161.129,-5.000],[0.00000000,0.55991605,0.82854934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[30.392,159.712,-5.000],[0.00000000,0.55521056,0.83170983,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[30.624,159.383,-4.749],[0.00000000,0.55411807,0.83243809,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[32.083,157.313,-3.166],[0.00000000,0.53616833,0.84411108,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.649,155.323,-1.583],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,0.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,5.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,6.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.215,153.333,15.000],[0.00000000,0.52501236,0.85109461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_486()
    MoveL [[71.574,164.382,6.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.574,164.382,5.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.574,164.382,0.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[74.453,163.879,-1.827],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.332,163.376,-3.653],[0.00000000,0.32733041,0.94490994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.448,162.969,-5.000],[0.00000000,0.33031346,0.94387129,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[80.202,162.824,-5.000],[0.00000000,0.33137520,0.94349906,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[81.852,162.507,-5.000],[0.00000000,0.33137520,0.94349906,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[85.733,161.760,-5.000],[0.00000000,0.34048796,0.94024888,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.583,160.864,-5.000],[0.00000000,0.34956885,0.93691068,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[89.890,160.792,-5.000],[0.00000000,0.34956885,0.93691068,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[93.433,159.968,-5.000],[0.00000000,0.36029574,0.93283813,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.934,158.981,-5.000],[0.00000000,0.37097520,0.92864277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[98.794,158.457,-5.000],[0.00000000,0.37097520,0.92864277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[100.435,157.995,-5.000],[0.00000000,0.38030585,0.92486078,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[102.055,157.467,-5.000],[0.00000000,0.38959794,0.92098504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[102.125,157.444,-5.000],[0.00000000,0.38959794,0.92098504,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[103.676,156.939,-5.000],[0.00000000,0.39654440,0.91801555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[105.210,156.388,-5.000],[0.00000000,0.40346822,0.91499366,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[105.277,156.363,-5.000],[0.00000000,0.40346822,0.91499366,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[106.744,155.836,-5.000],[0.00000000,0.41107759,0.91160036,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[108.192,155.260,-5.000],[0.00000000,0.41865843,0.90814378,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[108.256,155.235,-5.000],[0.00000000,0.41865843,0.90814378,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[109.640,154.685,-5.000],[0.00000000,0.42700784,0.90424792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[111.002,154.084,-5.000],[0.00000000,0.43532100,0.90027530,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[111.063,154.057,-5.000],[0.00000000,0.43532100,0.90027530,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[112.365,153.483,-5.000],[0.00000000,0.44449351,0.89578207,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[113.642,152.856,-5.000],[0.00000000,0.45361964,0.89119539,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[113.699,152.828,-5.000],[0.00000000,0.45361964,0.89119539,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[114.920,152.230,-5.000],[0.00000000,0.46370197,0.88599124,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[115.414,151.958,-5.000],[0.00000000,0.46786980,0.88379740,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[116.112,151.576,-4.503],[0.00000000,0.47372461,0.88067304,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_47, tBrush \WObj:=wCanvas;
    MoveL [[117.304,150.922,-3.653],[0.00000000,0.47911677,0.87775117,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[118.480,150.239,-2.803],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,0.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,5.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,6.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[122.359,147.987,15.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_487()
    MoveL [[70.560,158.579,6.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.560,158.579,5.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.560,158.579,0.000],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.439,158.076,-1.827],[0.00000000,0.32327961,0.94630349,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.318,157.574,-3.653],[0.00000000,0.32732623,0.94491139,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.434,157.167,-5.000],[0.00000000,0.33030620,0.94387383,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[79.188,157.022,-5.000],[0.00000000,0.33136685,0.94350199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[80.753,156.721,-5.000],[0.00000000,0.33136685,0.94350199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[84.513,155.997,-5.000],[0.00000000,0.34047710,0.94025281,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.243,155.129,-5.000],[0.00000000,0.34955549,0.93691566,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[88.573,155.052,-5.000],[0.00000000,0.34955549,0.93691566,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[91.972,154.261,-5.000],[0.00000000,0.36027808,0.93284495,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.330,153.315,-5.000],[0.00000000,0.37095328,0.92865153,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[97.131,152.808,-5.000],[0.00000000,0.37095328,0.92865153,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[98.689,152.369,-5.000],[0.00000000,0.38029089,0.92486693,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[100.229,151.867,-5.000],[0.00000000,0.38958989,0.92098844,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[100.307,151.842,-5.000],[0.00000000,0.38958989,0.92098844,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[101.769,151.366,-5.000],[0.00000000,0.39653512,0.91801955,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[103.215,150.846,-5.000],[0.00000000,0.40345773,0.91499828,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[103.292,150.818,-5.000],[0.00000000,0.40345773,0.91499828,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[104.661,150.326,-5.000],[0.00000000,0.41106549,0.91160582,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_73, tBrush \WObj:=wCanvas;
    MoveL [[106.013,149.788,-5.000],[0.00000000,0.41864472,0.90815010,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[106.088,149.759,-5.000],[0.00000000,0.41864472,0.90815010,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[107.366,149.251,-5.000],[0.00000000,0.42699199,0.90425540,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[108.624,148.696,-5.000],[0.00000000,0.43530304,0.90028399,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[108.696,148.664,-5.000],[0.00000000,0.43530304,0.90028399,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[109.882,148.141,-5.000],[0.00000000,0.44447273,0.89579238,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[111.045,147.571,-5.000],[0.00000000,0.45359609,0.89120738,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[111.114,147.536,-5.000],[0.00000000,0.45359609,0.89120738,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[112.209,147.000,-5.000],[0.00000000,0.46367478,0.88600547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[112.456,146.864,-5.000],[0.00000000,0.46600294,0.88478317,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[113.277,146.414,-4.415],[0.00000000,0.47369382,0.88068959,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[114.346,145.828,-3.653],[0.00000000,0.47910143,0.87775955,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[115.400,145.216,-2.891],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,0.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,5.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,6.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.401,142.893,15.000],[0.00000000,0.48449091,0.87479629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_488()
    MoveL [[202.539,90.532,6.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.539,90.532,5.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[202.539,90.532,0.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[205.709,87.510,-2.737],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.329,85.011,-5.000],[0.00000000,0.63537587,0.77220302,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.878,84.488,-5.000],[0.00000000,0.63421051,0.77316042,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[212.150,81.577,-5.000],[0.00000000,0.61512160,0.78843225,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[212.631,81.150,-5.000],[0.00000000,0.61331933,0.78983505,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[215.943,78.205,-5.000],[0.00000000,0.60512013,0.79613418,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.192,75.192,-5.000],[0.00000000,0.59628782,0.80277073,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[219.407,74.992,-5.000],[0.00000000,0.59543296,0.80340500,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[222.441,72.178,-5.000],[0.00000000,0.58820964,0.80870849,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.408,69.293,-5.000],[0.00000000,0.58029408,0.81440701,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[225.616,69.091,-5.000],[0.00000000,0.57940605,0.81503903,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[228.375,66.408,-5.000],[0.00000000,0.57323432,0.81939149,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.060,63.651,-5.000],[0.00000000,0.56631219,0.82419082,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[231.260,63.446,-5.000],[0.00000000,0.56538531,0.82482692,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[233.745,60.895,-5.000],[0.00000000,0.56038861,0.82822980,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.149,58.266,-5.000],[0.00000000,0.55458256,0.83212871,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[236.339,58.059,-5.000],[0.00000000,0.55361200,0.83277473,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[238.553,55.638,-5.000],[0.00000000,0.54996787,0.83518581,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.676,53.138,-5.000],[0.00000000,0.54545364,0.83814100,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[241.805,51.809,-5.000],[0.00000000,0.53899945,0.84230612,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[242.800,50.638,-5.000],[0.00000000,0.53998013,0.84167776,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[243.758,49.436,-5.000],[0.00000000,0.54060034,0.84127954,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[243.800,49.383,-5.000],[0.00000000,0.54033481,0.84145011,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[244.715,48.234,-5.000],[0.00000000,0.53951456,0.84197627,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[244.717,48.231,-5.000],[0.00000000,0.53951229,0.84197772,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0, tBrush \WObj:=wCanvas;
    MoveL [[245.603,47.063,-4.084],[0.00000000,0.53844794,0.84265878,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[246.491,45.893,-3.166],[0.00000000,0.55089863,0.83457216,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[247.273,44.650,-2.248],[0.00000000,0.56907931,0.82228264,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,0.000],[0.00000000,0.56907931,0.82228264,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,5.000],[0.00000000,0.56907931,0.82228264,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,6.000],[0.00000000,0.56907931,0.82228264,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.187,41.605,15.000],[0.00000000,0.56907931,0.82228264,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_489()
    MoveL [[205.634,97.486,6.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.634,97.486,5.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.634,97.486,0.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[210.351,92.988,-4.074],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[211.424,91.965,-5.000],[0.00000000,0.64155962,0.76707317,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[213.825,89.675,-5.000],[0.00000000,0.64300159,0.76586484,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.263,86.325,-5.000],[0.00000000,0.63201704,0.77495449,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[217.471,86.121,-5.000],[0.00000000,0.63122873,0.77559673,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[220.700,82.974,-5.000],[0.00000000,0.62374732,0.78162605,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.853,79.751,-5.000],[0.00000000,0.61567550,0.78799980,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[224.054,79.545,-5.000],[0.00000000,0.61486502,0.78863236,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[227.006,76.527,-5.000],[0.00000000,0.60843071,0.79360700,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.874,73.431,-5.000],[0.00000000,0.60135240,0.79898392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[230.068,73.222,-5.000],[0.00000000,0.60051470,0.79961372,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[232.743,70.334,-5.000],[0.00000000,0.59521733,0.80356476,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.327,67.364,-5.000],[0.00000000,0.58922427,0.80796953,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[235.511,67.153,-5.000],[0.00000000,0.58835511,0.80860266,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[237.911,64.395,-5.000],[0.00000000,0.58433400,0.81151326,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.210,61.552,-5.000],[0.00000000,0.57956572,0.81492550,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[240.383,61.338,-5.000],[0.00000000,0.57866191,0.81556753,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[242.510,58.709,-5.000],[0.00000000,0.57611190,0.81737083,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.524,55.993,-5.000],[0.00000000,0.57276249,0.81972137,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[245.452,54.743,-5.000],[0.00000000,0.56729522,0.82351450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[245.592,54.555,-4.853],[0.00000000,0.56646976,0.82408252,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[246.539,53.278,-3.859],[0.00000000,0.56832089,0.82280700,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[247.440,51.967,-2.866],[0.00000000,0.56983847,0.82175673,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[247.492,51.891,-2.808],[0.00000000,0.56949619,0.82199397,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[248.341,50.657,-1.872],[0.00000000,0.57518886,0.81802064,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[249.120,49.379,-0.936],[0.00000000,0.58053414,0.81423590,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,0.000],[0.00000000,0.57473957,0.81833638,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,5.000],[0.00000000,0.57473957,0.81833638,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,6.000],[0.00000000,0.57473957,0.81833638,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,48.100,15.000],[0.00000000,0.57473957,0.81833638,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_490()
    MoveL [[212.433,100.907,6.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.433,100.907,5.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.433,100.907,0.000],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.603,97.885,-2.737],[0.00000000,0.64091492,0.76761193,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.223,95.386,-5.000],[0.00000000,0.64961819,0.76026062,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[218.772,94.862,-5.000],[0.00000000,0.65143205,0.75870698,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.770,91.670,-5.000],[0.00000000,0.65031888,0.75966134,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[222.310,91.095,-5.000],[0.00000000,0.64825478,0.76142349,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[225.457,87.743,-5.000],[0.00000000,0.64141014,0.76719817,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.514,84.310,-5.000],[0.00000000,0.63401826,0.77331808,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[228.702,84.099,-5.000],[0.00000000,0.63325370,0.77394429,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[231.571,80.876,-5.000],[0.00000000,0.62750668,0.77861118,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.341,77.568,-5.000],[0.00000000,0.62116428,0.78368038,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[234.519,77.355,-5.000],[0.00000000,0.62037852,0.78430255,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[237.111,74.260,-5.000],[0.00000000,0.61582658,0.78788173,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.594,71.077,-5.000],[0.00000000,0.61063385,0.79191306,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[239.762,70.862,-5.000],[0.00000000,0.60982405,0.79253683,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[242.077,67.895,-5.000],[0.00000000,0.60661359,0.79499682,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.272,64.838,-5.000],[0.00000000,0.60271808,0.79795421,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[244.592,64.391,-5.000],[0.00000000,0.60099865,0.79925004,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_27, tBrush \WObj:=wCanvas;
    MoveL [[245.550,63.057,-5.000],[0.00000000,0.60191854,0.79855749,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[246.467,61.780,-4.018],[0.00000000,0.60281888,0.79787806,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[248.183,59.063,-2.009],[0.00000000,0.60387515,0.79707892,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,0.000],[0.00000000,0.59315472,0.80508849,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,5.000],[0.00000000,0.59315472,0.80508849,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,6.000],[0.00000000,0.59315472,0.80508849,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,56.346,15.000],[0.00000000,0.59315472,0.80508849,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_491()
    MoveL [[223.874,70.736,6.000],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.874,70.736,5.000],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.874,70.736,0.000],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.962,70.488,-1.827],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.050,70.240,-3.653],[0.00000000,0.19737713,0.98032763,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.904,70.044,-5.000],[0.00000000,0.19622164,0.98055957,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.139,69.974,-5.000],[0.00000000,0.19580999,0.98064185,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.730,69.845,-5.000],[0.00000000,0.19580999,0.98064185,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[210.100,69.512,-5.000],[0.00000000,0.19223439,0.98134904,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.475,69.127,-5.000],[0.00000000,0.18865623,0.98204319,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[206.131,69.090,-5.000],[0.00000000,0.18865623,0.98204319,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[202.850,68.742,-5.000],[0.00000000,0.18433982,0.98286257,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.577,68.335,-5.000],[0.00000000,0.18001984,0.98366298,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[199.232,68.293,-5.000],[0.00000000,0.18001984,0.98366298,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[196.303,67.929,-5.000],[0.00000000,0.17471014,0.98461991,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.382,67.502,-5.000],[0.00000000,0.16939535,0.98554818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[193.037,67.452,-5.000],[0.00000000,0.16939535,0.98554818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[190.461,67.076,-5.000],[0.00000000,0.16271335,0.98667338,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.895,66.630,-5.000],[0.00000000,0.15602389,0.98775328,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[187.551,66.570,-5.000],[0.00000000,0.15602389,0.98775328,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[185.330,66.184,-5.000],[0.00000000,0.14737653,0.98908046,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.124,65.720,-5.000],[0.00000000,0.13871788,0.99033194,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[183.027,65.700,-5.000],[0.00000000,0.13848223,0.99036492,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[180.918,65.256,-3.653],[0.00000000,0.13335811,0.99106792,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.723,64.745,-2.244],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,0.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,5.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,6.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.225,63.931,15.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_492()
    MoveL [[223.374,76.606,6.000],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.374,76.606,5.000],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.374,76.606,0.000],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.462,76.358,-1.827],[0.00000000,0.19894377,0.98001091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.550,76.110,-3.653],[0.00000000,0.19737645,0.98032777,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.404,75.913,-5.000],[0.00000000,0.19622044,0.98055981,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.640,75.843,-5.000],[0.00000000,0.19580862,0.98064213,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.199,75.711,-5.000],[0.00000000,0.19580862,0.98064213,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[209.522,75.375,-5.000],[0.00000000,0.19223253,0.98134941,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.851,74.984,-5.000],[0.00000000,0.18865388,0.98204364,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[205.516,74.949,-5.000],[0.00000000,0.18865388,0.98204364,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[202.179,74.594,-5.000],[0.00000000,0.18433654,0.98286318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.848,74.181,-5.000],[0.00000000,0.18001564,0.98366375,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[198.518,74.140,-5.000],[0.00000000,0.18001564,0.98366375,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[195.518,73.767,-5.000],[0.00000000,0.17470403,0.98462099,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.526,73.330,-5.000],[0.00000000,0.16938732,0.98554956,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[192.201,73.283,-5.000],[0.00000000,0.16938732,0.98554956,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[189.535,72.893,-5.000],[0.00000000,0.16270112,0.98667540,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.881,72.432,-5.000],[0.00000000,0.15600743,0.98775588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[186.564,72.377,-5.000],[0.00000000,0.15600743,0.98775588,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[184.226,71.970,-5.000],[0.00000000,0.14734982,0.98908444,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.904,71.482,-5.000],[0.00000000,0.13868091,0.99033712,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[181.691,71.437,-5.000],[0.00000000,0.13819075,0.99040563,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[179.582,70.994,-3.653],[0.00000000,0.13333961,0.99107041,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.271,70.455,-2.170],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,0.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,5.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,6.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.889,69.668,15.000],[0.00000000,0.12799443,0.99177489,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_493()
    MoveL [[210.298,115.959,6.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.298,115.959,5.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[210.298,115.959,0.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.817,119.541,-2.737],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.900,122.503,-5.000],[0.00000000,0.16844192,-0.98571158,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.337,123.124,-5.000],[0.00000000,0.16950714,-0.98552896,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[217.766,126.768,-5.000],[0.00000000,0.17564978,-0.98445272,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[218.299,127.567,-5.000],[0.00000000,0.17564978,-0.98445272,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[221.261,132.010,-5.000],[0.00000000,0.18729044,-0.98230458,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.009,136.589,-5.000],[0.00000000,0.19890486,-0.98001880,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[224.116,136.767,-5.000],[0.00000000,0.19890486,-0.98001880,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[226.972,141.524,-5.000],[0.00000000,0.20970119,-0.97776552,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.614,146.402,-5.000],[0.00000000,0.22047202,-0.97539330,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[229.719,146.595,-5.000],[0.00000000,0.22047202,-0.97539330,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[232.466,151.666,-5.000],[0.00000000,0.23046983,-0.97307947,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.003,156.845,-5.000],[0.00000000,0.24044337,-0.97066317,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[235.104,157.051,-5.000],[0.00000000,0.24044337,-0.97066317,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[237.742,162.437,-5.000],[0.00000000,0.24969372,-0.96832487,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.172,167.919,-5.000],[0.00000000,0.25892134,-0.96589841,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.021,169.833,-5.000],[0.00000000,0.25892134,-0.96589841,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.795,173.836,-5.000],[0.00000000,0.26327861,-0.96471984,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.091,174.536,-5.000],[0.00000000,0.26403320,-0.96451359,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[244.498,177.871,-2.737],[0.00000000,0.26763051,-0.96352162,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,0.000],[0.00000000,0.26763051,-0.96352162,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,5.000],[0.00000000,0.26763051,-0.96352162,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,6.000],[0.00000000,0.26763051,-0.96352162,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.200,181.907,15.000],[0.00000000,0.26763051,-0.96352162,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_494()
    MoveL [[214.689,109.742,6.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.689,109.742,5.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[214.689,109.742,0.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.027,114.488,-3.626],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.291,116.286,-5.000],[0.00000000,0.16580727,-0.98615818,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.200,119.000,-5.000],[0.00000000,0.16950373,-0.98552955,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.260,123.590,-5.000],[0.00000000,0.17564296,-0.98445394,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.319,128.179,-5.000],[0.00000000,0.18728410,-0.98230579,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.158,132.908,-5.000],[0.00000000,0.19889901,-0.98001999,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[230.259,133.076,-5.000],[0.00000000,0.19889901,-0.98001999,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[233.199,137.974,-5.000],[0.00000000,0.20969579,-0.97776668,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.920,142.996,-5.000],[0.00000000,0.22046707,-0.97539442,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[236.019,143.179,-5.000],[0.00000000,0.22046707,-0.97539442,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[238.839,148.384,-5.000],[0.00000000,0.23046529,-0.97308055,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.443,153.700,-5.000],[0.00000000,0.24043923,-0.97066419,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[241.600,154.021,-5.000],[0.00000000,0.24043923,-0.97066419,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[244.239,159.409,-5.000],[0.00000000,0.24968993,-0.96832584,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.671,164.894,-5.000],[0.00000000,0.25891791,-0.96589933,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[246.769,165.115,-5.000],[0.00000000,0.25891791,-0.96589933,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[249.095,170.361,-1.413],[0.00000000,0.25891791,-0.96589933,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[249.400,171.050,-0.942],[0.00000000,0.27799530,-0.96058243,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[249.650,171.761,-0.471],[0.00000000,0.29696366,-0.95488878,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,0.000],[0.00000000,0.29696366,-0.95488878,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,5.000],[0.00000000,0.29696366,-0.95488878,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,6.000],[0.00000000,0.29696366,-0.95488878,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,172.472,15.000],[0.00000000,0.29696366,-0.95488878,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_495()
    MoveL [[222.025,107.712,6.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.025,107.712,5.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.025,107.712,0.000],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[224.544,111.294,-2.737],[0.00000000,0.16335792,-0.98656687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.627,114.256,-5.000],[0.00000000,0.16843645,-0.98571252,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[227.063,114.876,-5.000],[0.00000000,0.16950053,-0.98553010,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[229.493,118.520,-5.000],[0.00000000,0.17563656,-0.98445508,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[230.221,119.612,-5.000],[0.00000000,0.17563656,-0.98445508,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[233.378,124.348,-5.000],[0.00000000,0.18727814,-0.98230693,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.307,129.228,-5.000],[0.00000000,0.19889348,-0.98002111,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[236.402,129.386,-5.000],[0.00000000,0.19889348,-0.98002111,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[239.426,134.423,-5.000],[0.00000000,0.20969068,-0.97776777,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.225,139.589,-5.000],[0.00000000,0.22046237,-0.97539548,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[242.629,140.335,-5.000],[0.00000000,0.22046237,-0.97539548,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[245.211,145.101,-5.000],[0.00000000,0.23247546,-0.97260226,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[246.441,147.664,-5.000],[0.00000000,0.23875993,-0.97107862,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.556,149.990,-3.388],[0.00000000,0.24445318,-0.96966110,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,0.000],[0.00000000,0.24445318,-0.96966110,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,5.000],[0.00000000,0.24445318,-0.96966110,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,6.000],[0.00000000,0.24445318,-0.96966110,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,154.878,15.000],[0.00000000,0.24445318,-0.96966110,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_496()
    MoveL [[249.900,143.153,6.000],[0.00000000,0.08724492,-0.99618689,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,143.153,5.000],[0.00000000,0.08724492,-0.99618689,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,143.153,0.000],[0.00000000,0.08724492,-0.99618689,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[247.176,140.430,-2.407],[0.00000000,0.11162841,-0.99375002,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.453,137.707,-4.814],[0.00000000,0.13587399,-0.99072613,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[244.243,137.496,-5.000],[0.00000000,0.13785618,-0.99045226,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[241.736,134.976,-5.000],[0.00000000,0.16121890,-0.98691867,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[241.190,134.427,-5.000],[0.00000000,0.16609754,-0.98610933,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[239.825,133.056,-5.000],[0.00000000,0.17988826,-0.98368705,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[238.460,131.684,-5.000],[0.00000000,0.19351027,-0.98109825,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[237.115,130.293,-5.000],[0.00000000,0.20811321,-0.97810474,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[235.770,128.903,-5.000],[0.00000000,0.22253686,-0.97492428,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[235.509,128.633,-5.000],[0.00000000,0.22498377,-0.97436251,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[234.294,127.377,-5.000],[0.00000000,0.23836658,-0.97117525,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[233.079,126.122,-5.000],[0.00000000,0.25161681,-0.96782694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[231.886,124.845,-5.000],[0.00000000,0.26592262,-0.96399438,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[230.692,123.569,-5.000],[0.00000000,0.28008313,-0.95997575,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[230.310,123.160,-5.000],[0.00000000,0.28393441,-0.95884371,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[230.036,122.867,-4.749],[0.00000000,0.28669533,-0.95802181,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[229.171,121.942,-3.957],[0.00000000,0.31017321,-0.95068006,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[228.306,121.017,-3.166],[0.00000000,0.33342916,-0.94277516,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[227.563,119.992,-2.374],[0.00000000,0.34805403,-0.93747447,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[226.819,118.966,-1.583],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,0.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,5.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,6.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.333,116.916,15.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_497()
    MoveL [[249.900,153.843,6.000],[0.00000000,0.11542972,-0.99331565,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.843,5.000],[0.00000000,0.11542972,-0.99331565,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,153.843,0.000],[0.00000000,0.11542972,-0.99331565,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[247.787,151.384,-2.026],[0.00000000,0.11542972,-0.99331565,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.675,148.925,-4.052],[0.00000000,0.11464563,-0.99340645,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[244.683,147.778,-5.000],[0.00000000,0.12390201,-0.99229446,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[243.555,146.473,-5.000],[0.00000000,0.13426795,-0.99094506,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[242.372,145.104,-5.000],[0.00000000,0.14538950,-0.98937450,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[240.968,143.480,-5.000],[0.00000000,0.16071707,-0.98700052,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.563,141.856,-5.000],[0.00000000,0.17580580,-0.98442487,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.191,140.205,-5.000],[0.00000000,0.19176490,-0.98144089,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.818,138.555,-5.000],[0.00000000,0.20747782,-0.97823972,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[236.577,138.265,-5.000],[0.00000000,0.20980175,-0.97774395,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[235.324,136.760,-5.000],[0.00000000,0.22455243,-0.97446201,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[234.072,135.254,-5.000],[0.00000000,0.23911937,-0.97099018,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[232.854,133.720,-5.000],[0.00000000,0.25462249,-0.96704053,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[231.637,132.186,-5.000],[0.00000000,0.26992903,-0.96288022,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[231.404,131.893,-5.000],[0.00000000,0.27230952,-0.96220971,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[230.302,130.506,-5.000],[0.00000000,0.28680189,-0.95798992,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[229.201,129.119,-5.000],[0.00000000,0.30114245,-0.95357917,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[228.138,127.701,-5.000],[0.00000000,0.31648260,-0.94859832,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[227.075,126.284,-5.000],[0.00000000,0.33165495,-0.94340076,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[226.913,126.068,-5.000],[0.00000000,0.33345840,-0.94276482,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[225.823,124.614,-5.000],[0.00000000,0.34761715,-0.93763656,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[224.950,123.450,-4.091],[0.00000000,0.35884188,-0.93339836,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[223.029,120.801,-2.045],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,0.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,5.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,6.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.108,118.151,15.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_498()
    MoveL [[246.076,160.236,6.000],[0.00000000,0.10967546,-0.99396745,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.076,160.236,5.000],[0.00000000,0.10967546,-0.99396745,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.076,160.236,0.000],[0.00000000,0.10967546,-0.99396745,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.184,156.947,-2.737],[0.00000000,0.10967546,-0.99396745,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.793,154.229,-5.000],[0.00000000,0.12775741,-0.99180545,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[240.292,153.659,-5.000],[0.00000000,0.13154286,-0.99131048,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[238.996,151.893,-5.000],[0.00000000,0.15603755,-0.98775112,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.701,150.128,-5.000],[0.00000000,0.18018604,-0.98363255,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[237.262,149.530,-5.000],[0.00000000,0.18462299,-0.98280942,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[235.968,147.768,-5.000],[0.00000000,0.20071279,-0.97965013,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.674,146.005,-5.000],[0.00000000,0.21654911,-0.97627173,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.427,144.210,-5.000],[0.00000000,0.23320156,-0.97242842,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.179,142.415,-5.000],[0.00000000,0.24959224,-0.96835103,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[231.967,142.109,-5.000],[0.00000000,0.25182291,-0.96777333,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[230.825,140.466,-5.000],[0.00000000,0.26742534,-0.96357859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.684,138.824,-5.000],[0.00000000,0.28282632,-0.95917114,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.594,137.147,-5.000],[0.00000000,0.29909746,-0.95422257,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.504,135.470,-5.000],[0.00000000,0.31515258,-0.94904102,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[227.302,135.160,-5.000],[0.00000000,0.31741960,-0.94828519,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[226.313,133.638,-5.000],[0.00000000,0.33287472,-0.94297106,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[225.323,132.115,-5.000],[0.00000000,0.34815529,-0.93743687,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[224.391,130.557,-5.000],[0.00000000,0.36435326,-0.93126081,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[223.459,128.999,-5.000],[0.00000000,0.38035795,-0.92483935,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[223.101,128.402,-5.000],[0.00000000,0.38479947,-0.92300020,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[222.894,128.057,-4.749],[0.00000000,0.38735565,-0.92193037,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[221.594,125.883,-3.166],[0.00000000,0.38304443,-0.92372992,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.107,123.833,-1.583],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,0.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,5.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,6.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.621,121.783,15.000],[0.00000000,0.36259468,-0.93194694,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_499()
    MoveL [[204.503,109.818,6.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.503,109.818,5.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.503,109.818,0.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[205.630,112.515,-1.827],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.758,115.211,-3.653],[0.00000000,0.33724428,-0.94141717,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.594,117.197,-5.000],[0.00000000,0.33678604,-0.94158120,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.892,117.905,-5.000],[0.00000000,0.33662281,-0.94163957,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.372,119.044,-5.000],[0.00000000,0.33662281,-0.94163957,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[209.736,122.281,-5.000],[0.00000000,0.33520651,-0.94214468,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.119,125.510,-5.000],[0.00000000,0.33378946,-0.94264765,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[211.246,125.807,-5.000],[0.00000000,0.33378946,-0.94264765,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[212.502,128.739,-5.000],[0.00000000,0.33208183,-0.94325058,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.779,131.663,-5.000],[0.00000000,0.33037311,-0.94385042,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[213.908,131.957,-5.000],[0.00000000,0.33037311,-0.94385042,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[215.056,134.586,-5.000],[0.00000000,0.32827422,-0.94458247,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.228,137.204,-5.000],[0.00000000,0.32617370,-0.94530985,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[216.359,137.496,-5.000],[0.00000000,0.32617370,-0.94530985,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[217.400,139.822,-5.000],[0.00000000,0.32353219,-0.94621716,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.467,142.137,-5.000],[0.00000000,0.32088815,-0.94711710,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[218.631,142.494,-5.000],[0.00000000,0.32064216,-0.94720040,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[219.534,144.451,-3.653],[0.00000000,0.31929447,-0.94765555,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.616,146.758,-2.060],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,0.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,5.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,6.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.016,149.743,15.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_500()
    MoveL [[209.938,107.546,6.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.938,107.546,5.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.938,107.546,0.000],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.065,110.243,-1.827],[0.00000000,0.33786561,-0.94119436,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.192,112.939,-3.653],[0.00000000,0.33724440,-0.94141713,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.029,114.925,-5.000],[0.00000000,0.33678625,-0.94158113,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.327,115.632,-5.000],[0.00000000,0.33662304,-0.94163949,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[213.802,116.760,-5.000],[0.00000000,0.33662304,-0.94163949,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[215.158,119.979,-5.000],[0.00000000,0.33520683,-0.94214457,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.533,123.190,-5.000],[0.00000000,0.33378986,-0.94264751,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[216.662,123.491,-5.000],[0.00000000,0.33378986,-0.94264751,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[217.909,126.401,-5.000],[0.00000000,0.33208239,-0.94325038,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.176,129.303,-5.000],[0.00000000,0.33037383,-0.94385017,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[219.307,129.603,-5.000],[0.00000000,0.33037383,-0.94385017,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[220.444,132.205,-5.000],[0.00000000,0.32827526,-0.94458211,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.604,134.796,-5.000],[0.00000000,0.32617507,-0.94530938,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[221.738,135.096,-5.000],[0.00000000,0.32617507,-0.94530938,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[222.764,137.388,-5.000],[0.00000000,0.32353429,-0.94621645,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.815,139.668,-5.000],[0.00000000,0.32089098,-0.94711614,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[223.964,139.992,-5.000],[0.00000000,0.32066479,-0.94719274,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[224.866,141.949,-3.653],[0.00000000,0.31929589,-0.94765507,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.933,144.222,-2.084],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,0.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,5.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,6.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[227.349,147.240,15.000],[0.00000000,0.31769989,-0.94819132,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_501()
    MoveL [[188.861,179.821,6.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.861,179.821,5.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[188.861,179.821,0.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[188.883,182.353,-1.583],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.905,184.886,-3.166],[0.00000000,0.63980859,-0.76853430,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.787,187.416,-4.749],[0.00000000,0.64333249,-0.76558690,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.768,187.817,-5.000],[0.00000000,0.64220631,-0.76653184,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.549,192.511,-5.000],[0.00000000,0.62888950,-0.77749469,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.268,198.504,-5.000],[0.00000000,0.61178553,-0.79102369,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.978,204.497,-5.000],[0.00000000,0.59343940,-0.80487867,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[187.923,205.627,-5.000],[0.00000000,0.58983990,-0.80752022,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[187.632,211.620,-5.000],[0.00000000,0.57074567,-0.82112690,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.329,217.612,-5.000],[0.00000000,0.55009850,-0.83509978,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[187.297,218.242,-5.000],[0.00000000,0.54783694,-0.83658513,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[186.995,224.234,-5.000],[0.00000000,0.52622766,-0.85034373,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.837,227.230,-5.000],[0.00000000,0.51456718,-0.85745007,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.679,230.226,-5.000],[0.00000000,0.50260556,-0.86451585,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[186.587,231.973,-5.000],[0.00000000,0.49534768,-0.86869481,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[186.472,234.160,-5.000],[0.00000000,0.47925076,-0.87767802,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.357,236.346,-5.000],[0.00000000,0.46284975,-0.88643675,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.365,237.105,-5.000],[0.00000000,0.46044611,-0.88768766,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.401,240.726,-2.737],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,0.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,5.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,6.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.444,245.105,15.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_502()
    MoveL [[192.994,178.305,6.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.994,178.305,5.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.994,178.305,0.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.022,181.578,-2.045],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.050,184.850,-4.091],[0.00000000,0.62909121,-0.77733149,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.063,186.305,-5.000],[0.00000000,0.62494271,-0.78067062,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[193.079,188.122,-5.000],[0.00000000,0.61972071,-0.78482242,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[193.117,192.460,-5.000],[0.00000000,0.60711835,-0.79461142,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.169,198.460,-5.000],[0.00000000,0.58918876,-0.80799543,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.224,204.460,-5.000],[0.00000000,0.56998821,-0.82165287,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[193.234,205.568,-5.000],[0.00000000,0.56638388,-0.82414156,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[193.288,211.568,-5.000],[0.00000000,0.54639178,-0.83752971,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.345,217.568,-5.000],[0.00000000,0.52481340,-0.85121730,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[193.350,218.173,-5.000],[0.00000000,0.52259447,-0.85258138,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[193.379,221.173,-5.000],[0.00000000,0.51142145,-0.85933003,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.407,224.173,-5.000],[0.00000000,0.50000362,-0.86602331,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.436,227.173,-5.000],[0.00000000,0.48783474,-0.87293601,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.465,230.172,-5.000],[0.00000000,0.47536054,-0.87979109,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[193.470,230.616,-5.000],[0.00000000,0.47349427,-0.88079690,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[193.497,233.446,-5.000],[0.00000000,0.46139561,-0.88719451,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.525,236.275,-5.000],[0.00000000,0.44897692,-0.89354335,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.558,239.593,-5.000],[0.00000000,0.44895183,-0.89355596,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.581,241.934,-3.537],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,0.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,5.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,6.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[193.638,247.593,15.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_503()
    MoveL [[197.151,179.749,6.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.151,179.749,5.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.151,179.749,0.000],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.173,182.282,-1.583],[0.00000000,0.62911951,-0.77730859,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.195,184.814,-3.166],[0.00000000,0.61825073,-0.78598094,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.358,187.342,-4.749],[0.00000000,0.59989779,-0.80007665,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.384,187.743,-5.000],[0.00000000,0.59872071,-0.80095787,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.685,192.429,-5.000],[0.00000000,0.58482183,-0.81116177,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.070,198.417,-5.000],[0.00000000,0.56611612,-0.82432551,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.470,204.403,-5.000],[0.00000000,0.54612273,-0.83770518,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[198.545,205.529,-5.000],[0.00000000,0.54238737,-0.84012853,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[198.945,211.516,-5.000],[0.00000000,0.52155942,-0.85321496,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.360,217.501,-5.000],[0.00000000,0.49912792,-0.86652832,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[199.404,218.126,-5.000],[0.00000000,0.49679629,-0.86786718,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[199.611,221.119,-5.000],[0.00000000,0.48517261,-0.87441840,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.819,224.111,-5.000],[0.00000000,0.47330268,-0.88089987,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.035,227.104,-5.000],[0.00000000,0.46067429,-0.88756926,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.251,230.096,-5.000],[0.00000000,0.44773954,-0.89416403,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[200.377,231.836,-5.000],[0.00000000,0.44025401,-0.89787327,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[200.693,236.204,-5.000],[0.00000000,0.43498911,-0.90043571,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.700,236.963,-5.000],[0.00000000,0.43741348,-0.89926050,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[200.737,240.583,-2.737],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,0.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,5.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,6.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[200.780,244.962,15.000],[0.00000000,0.44893413,-0.89356486,0.00000000],[0,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_504()
    MoveL [[105.283,200.615,6.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.283,200.615,5.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.283,200.615,0.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[101.344,201.025,-2.476],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.470,201.221,-3.653],[0.00000000,0.28768237,0.95772588,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.594,201.394,-4.831],[0.00000000,0.28496160,0.95853893,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[97.324,201.419,-5.000],[0.00000000,0.28435266,0.95871975,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[95.718,201.568,-5.000],[0.00000000,0.28072353,0.95978867,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[93.839,201.709,-5.000],[0.00000000,0.27647999,0.96101967,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[93.501,201.734,-5.000],[0.00000000,0.27647999,0.96101967,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[91.284,201.901,-5.000],[0.00000000,0.27332157,0.96192272,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.066,202.037,-5.000],[0.00000000,0.27016021,0.96281538,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[88.730,202.058,-5.000],[0.00000000,0.27016021,0.96281538,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[86.175,202.216,-5.000],[0.00000000,0.26771665,0.96349769,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.619,202.348,-5.000],[0.00000000,0.26527137,0.96417379,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[83.285,202.365,-5.000],[0.00000000,0.26527137,0.96417379,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[80.395,202.514,-5.000],[0.00000000,0.26332516,0.96470714,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.503,202.639,-5.000],[0.00000000,0.26137789,0.96523655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[77.169,202.654,-5.000],[0.00000000,0.26137789,0.96523655,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[73.944,202.794,-5.000],[0.00000000,0.25979148,0.96566474,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.718,202.913,-5.000],[0.00000000,0.25820436,0.96609032,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[69.745,202.949,-5.000],[0.00000000,0.25820436,0.96609032,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[68.978,202.977,-5.000],[0.00000000,0.25802367,0.96613860,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[66.825,203.056,-3.653],[0.00000000,0.25751632,0.96627395,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.904,203.156,-1.827],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,0.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,5.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,6.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.983,203.255,15.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_505()
    MoveL [[105.894,206.474,6.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.894,206.474,5.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.894,206.474,0.000],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[102.015,206.878,-2.437],[0.00000000,0.29040083,0.95690509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.080,207.079,-3.653],[0.00000000,0.28768930,0.95772380,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.143,207.259,-4.869],[0.00000000,0.28497546,0.95853481,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[97.934,207.278,-5.000],[0.00000000,0.28451926,0.95867032,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[96.206,207.439,-5.000],[0.00000000,0.28073314,0.95978586,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[94.265,207.584,-5.000],[0.00000000,0.27648533,0.96101814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[93.944,207.608,-5.000],[0.00000000,0.27648533,0.96101814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[91.683,207.778,-5.000],[0.00000000,0.27332541,0.96192163,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.420,207.917,-5.000],[0.00000000,0.27016255,0.96281473,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[89.095,207.937,-5.000],[0.00000000,0.27016255,0.96281473,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[86.507,208.097,-5.000],[0.00000000,0.26771838,0.96349721,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.917,208.231,-5.000],[0.00000000,0.26527250,0.96417348,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[83.590,208.247,-5.000],[0.00000000,0.26527250,0.96417348,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[80.673,208.398,-5.000],[0.00000000,0.26332603,0.96470690,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.755,208.525,-5.000],[0.00000000,0.26137848,0.96523639,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[77.426,208.539,-5.000],[0.00000000,0.26137848,0.96523639,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[74.179,208.680,-5.000],[0.00000000,0.25979194,0.96566462,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.932,208.800,-5.000],[0.00000000,0.25820469,0.96609023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[69.946,208.836,-5.000],[0.00000000,0.25820469,0.96609023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[69.179,208.864,-5.000],[0.00000000,0.25802395,0.96613852,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[67.025,208.944,-3.653],[0.00000000,0.25751649,0.96627390,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.104,209.043,-1.827],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,0.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,5.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,6.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.183,209.142,15.000],[0.00000000,0.25682815,0.96645709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_506()
    MoveL [[6.331,174.166,6.000],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.331,174.166,5.000],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.331,174.166,0.000],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[6.521,171.250,-1.827],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.711,168.334,-3.653],[0.00000000,0.83758365,0.54630909,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.875,166.185,-5.000],[0.00000000,0.83645204,0.54804013,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.933,165.420,-5.000],[0.00000000,0.83604810,0.54865615,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[7.287,160.788,-5.000],[0.00000000,0.83604810,0.54865615,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.744,154.806,-5.000],[0.00000000,0.83317006,0.55301686,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.325,148.834,-5.000],[0.00000000,0.83026927,0.55736248,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.838,143.570,-5.000],[0.00000000,0.83026927,0.55736248,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.913,142.806,-5.000],[0.00000000,0.82991248,0.55789360,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[9.121,140.661,-3.653],[0.00000000,0.82890898,0.55938350,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.433,137.755,-1.827],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,0.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,5.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,6.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.745,134.849,15.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_507()
    MoveL [[12.210,174.549,6.000],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.210,174.549,5.000],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[12.210,174.549,0.000],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[12.399,171.633,-1.827],[0.00000000,0.83911261,0.54395774,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.589,168.716,-3.653],[0.00000000,0.83758331,0.54630962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.753,166.568,-5.000],[0.00000000,0.83645144,0.54804104,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[12.812,165.802,-5.000],[0.00000000,0.83604742,0.54865720,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[13.155,161.300,-5.000],[0.00000000,0.83604742,0.54865720,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.612,155.317,-5.000],[0.00000000,0.83316945,0.55301778,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.194,149.345,-5.000],[0.00000000,0.83026874,0.55736327,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.695,144.198,-5.000],[0.00000000,0.83026874,0.55736327,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[14.770,143.434,-5.000],[0.00000000,0.82991202,0.55789429,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[14.979,141.289,-3.653],[0.00000000,0.82890872,0.55938389,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.290,138.383,-1.827],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,0.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,5.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,6.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.602,135.477,15.000],[0.00000000,0.82754377,0.56140119,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_508()
    MoveL [[46.851,132.221,6.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.851,132.221,5.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.851,132.221,0.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.034,132.423,-3.013],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.858,132.556,-5.000],[0.00000000,0.34216338,0.93964048,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[38.100,132.588,-5.000],[0.00000000,0.34517102,0.93853981,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.185,133.014,-5.000],[0.00000000,0.34220841,0.93962408,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[33.906,133.044,-5.000],[0.00000000,0.34090300,0.94009848,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[30.270,133.440,-5.000],[0.00000000,0.32650348,0.94519600,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.639,133.873,-5.000],[0.00000000,0.31113210,0.95036667,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[26.361,133.906,-5.000],[0.00000000,0.30977767,0.95080902,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[23.008,134.307,-5.000],[0.00000000,0.29646681,0.95504316,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.660,134.747,-5.000],[0.00000000,0.28206191,0.95939621,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[19.383,134.784,-5.000],[0.00000000,0.28063886,0.95981343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[16.312,135.188,-5.000],[0.00000000,0.26841601,0.96330309,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.247,135.636,-5.000],[0.00000000,0.25497451,0.96694777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[12.971,135.676,-5.000],[0.00000000,0.25346141,0.96734550,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[10.183,136.084,-5.000],[0.00000000,0.24240458,0.97017525,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.975,136.446,-5.000],[0.00000000,0.23253959,0.97258693,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[7.402,136.540,-4.637],[0.00000000,0.22999424,0.97319199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[6.891,136.623,-4.313],[0.00000000,0.22696166,0.97390369,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_31, tBrush \WObj:=wCanvas;
    MoveL [[4.621,136.995,-2.876],[0.00000000,0.21961428,0.97558678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.360,137.424,-1.438],[0.00000000,0.21058442,0.97757568,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,0.000],[0.00000000,0.19553971,0.98069578,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,5.000],[0.00000000,0.19553971,0.98069578,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,6.000],[0.00000000,0.19553971,0.98069578,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,137.852,15.000],[0.00000000,0.19553971,0.98069578,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_509()
    MoveL [[49.708,139.276,6.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.708,139.276,5.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.708,139.276,0.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.309,139.586,-4.629],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[41.715,139.611,-5.000],[0.00000000,0.32961690,0.94411477,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[38.400,139.750,-5.000],[0.00000000,0.33010648,0.94394370,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.492,139.923,-5.000],[0.00000000,0.31196161,0.95009471,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[34.209,139.936,-5.000],[0.00000000,0.31062372,0.95053296,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[30.583,140.097,-5.000],[0.00000000,0.29491108,0.95552470,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.959,140.278,-5.000],[0.00000000,0.27819487,0.96052465,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[26.676,140.292,-5.000],[0.00000000,0.27680429,0.96092632,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[23.334,140.459,-5.000],[0.00000000,0.26199462,0.96506933,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.992,140.647,-5.000],[0.00000000,0.24605422,0.96925607,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[19.710,140.662,-5.000],[0.00000000,0.24458970,0.96962667,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[16.650,140.835,-5.000],[0.00000000,0.23062870,0.97304183,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.592,141.030,-5.000],[0.00000000,0.21540603,0.97652457,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[13.310,141.048,-5.000],[0.00000000,0.21384375,0.97686788,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[10.534,141.225,-5.000],[0.00000000,0.20073686,0.97964520,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.074,141.405,-5.000],[0.00000000,0.18786635,0.98219460,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[7.759,141.428,-4.802],[0.00000000,0.18622489,0.98250715,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_19, tBrush \WObj:=wCanvas;
    MoveL [[7.428,141.452,-4.595],[0.00000000,0.18423794,0.98288167,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[4.983,141.630,-3.063],[0.00000000,0.17277593,0.98496116,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.542,141.840,-1.532],[0.00000000,0.15944794,0.98720634,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,0.000],[0.00000000,0.14304079,0.98971679,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,5.000],[0.00000000,0.14304079,0.98971679,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,6.000],[0.00000000,0.14304079,0.98971679,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.050,15.000],[0.00000000,0.14304079,0.98971679,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_510()
    MoveL [[47.452,146.545,6.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.452,146.545,5.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.452,146.545,0.000],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.600,146.748,-3.035],[0.00000000,0.32952927,0.94414536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.459,146.880,-5.000],[0.00000000,0.31768752,0.94819547,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[38.700,146.912,-5.000],[0.00000000,0.31482106,0.94915104,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.749,146.872,-5.000],[0.00000000,0.29795154,0.95458100,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[34.798,146.833,-5.000],[0.00000000,0.28111950,0.95967277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[34.515,146.827,-5.000],[0.00000000,0.27976149,0.96006953,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[30.897,146.754,-5.000],[0.00000000,0.26268093,0.96488275,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.278,146.682,-5.000],[0.00000000,0.24457875,0.96962943,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[26.995,146.677,-5.000],[0.00000000,0.24316698,0.96998444,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[23.659,146.610,-5.000],[0.00000000,0.22678703,0.97394437,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.324,146.546,-5.000],[0.00000000,0.20925628,0.97786083,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[20.041,146.540,-5.000],[0.00000000,0.20776885,0.97817795,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[16.988,146.481,-5.000],[0.00000000,0.19197394,0.98140002,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.936,146.424,-5.000],[0.00000000,0.17489505,0.98458708,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[13.653,146.418,-5.000],[0.00000000,0.17330728,0.98486780,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_14, tBrush \WObj:=wCanvas;
    MoveL [[10.884,146.366,-5.000],[0.00000000,0.15801783,0.98743626,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.115,146.316,-5.000],[0.00000000,0.14129818,0.98996708,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[8.097,146.315,-5.000],[0.00000000,0.14118520,0.98998320,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[7.832,146.311,-4.835],[0.00000000,0.13958027,0.99021076,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[5.346,146.265,-3.281],[0.00000000,0.12474416,0.99218894,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.861,146.222,-1.727],[0.00000000,0.10830968,0.99411720,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.514,146.181,-0.260],[0.00000000,0.09271287,0.99569289,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.444,146.180,-0.216],[0.00000000,0.10975493,0.99395868,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.375,146.178,-0.173],[0.00000000,0.12676486,0.99193279,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.306,146.187,-0.130],[0.00000000,0.14419372,0.98954948,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.238,146.195,-0.087],[0.00000000,0.16157797,0.98685995,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,0.000],[0.00000000,0.16157797,0.98685995,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,5.000],[0.00000000,0.16157797,0.98685995,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,6.000],[0.00000000,0.16157797,0.98685995,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,146.212,15.000],[0.00000000,0.16157797,0.98685995,0.00000000],[-1,0,-2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_511()
    MoveL [[0.100,149.128,6.000],[0.00000000,0.42825698,0.90365699,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,149.128,5.000],[0.00000000,0.42825698,0.90365699,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,149.128,0.000],[0.00000000,0.42825698,0.90365699,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.576,148.927,-0.323],[0.00000000,0.42825698,0.90365699,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[1.052,148.726,-0.646],[0.00000000,0.42485445,0.90526167,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[1.530,148.532,-0.968],[0.00000000,0.42144591,0.90685354,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[3.098,147.898,-2.025],[0.00000000,0.42144591,0.90685354,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.144,147.070,-3.405],[0.00000000,0.42858826,0.90349992,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.163,146.178,-4.784],[0.00000000,0.43570393,0.90009004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[7.444,146.053,-4.976],[0.00000000,0.43570393,0.90009004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[7.478,146.038,-5.000],[0.00000000,0.43578657,0.90005004,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[9.743,145.037,-5.000],[0.00000000,0.44116608,0.89742548,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.017,143.965,-5.000],[0.00000000,0.44661192,0.89472777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[12.300,143.832,-5.000],[0.00000000,0.44661192,0.89472777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[12.909,143.545,-5.000],[0.00000000,0.44715282,0.89445757,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[14.858,142.626,-3.653],[0.00000000,0.44888572,0.89358917,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.403,141.395,-1.886],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,0.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,5.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,6.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[20.119,140.081,15.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_512()
    MoveL [[0.100,142.798,6.000],[0.00000000,0.42719020,0.90416178,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.798,5.000],[0.00000000,0.42719020,0.90416178,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,142.798,0.000],[0.00000000,0.42719020,0.90416178,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.471,142.223,-0.929],[0.00000000,0.42719020,0.90416178,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[2.842,141.648,-1.858],[0.00000000,0.43145850,0.90213279,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[4.202,141.047,-2.788],[0.00000000,0.43571715,0.90008364,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[5.067,140.664,-3.379],[0.00000000,0.43571715,0.90008364,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[7.293,139.680,-4.900],[0.00000000,0.44117584,0.89742068,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[7.438,139.612,-5.000],[0.00000000,0.44153535,0.89724385,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_09, tBrush \WObj:=wCanvas;
    MoveL [[9.493,138.643,-5.000],[0.00000000,0.44661825,0.89472462,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[9.792,138.502,-5.000],[0.00000000,0.44661825,0.89472462,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[10.343,138.243,-5.000],[0.00000000,0.44711859,0.89447469,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z0, tBrush \WObj:=wCanvas;
    MoveL [[12.292,137.324,-3.653],[0.00000000,0.44888888,0.89358759,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.780,136.120,-1.926],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,0.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,5.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,6.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.554,134.778,15.000],[0.00000000,0.45115661,0.89244480,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_513()
    MoveL [[3.508,95.607,6.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.508,95.607,5.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.508,95.607,0.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.752,92.649,-1.855],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.990,89.782,-3.653],[0.00000000,0.83314629,0.55305267,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.185,87.636,-5.000],[0.00000000,0.83228495,0.55434805,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[4.251,86.917,-5.000],[0.00000000,0.83199609,0.55478150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[4.281,86.590,-5.000],[0.00000000,0.83199609,0.55478150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[4.512,84.053,-5.000],[0.00000000,0.82922077,0.55892121,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.794,81.520,-5.000],[0.00000000,0.82642485,0.56304704,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[4.829,81.199,-5.000],[0.00000000,0.82642485,0.56304704,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[5.075,78.988,-5.000],[0.00000000,0.82273759,0.56842138,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.379,76.784,-5.000],[0.00000000,0.81901538,0.57377157,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[5.422,76.472,-5.000],[0.00000000,0.81901538,0.57377157,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_16, tBrush \WObj:=wCanvas;
    MoveL [[5.683,74.579,-5.000],[0.00000000,0.81389079,0.58101789,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[6.010,72.698,-5.000],[0.00000000,0.80870209,0.58821844,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[6.194,71.645,-5.000],[0.00000000,0.80870209,0.58821844,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[6.338,70.816,-5.000],[0.00000000,0.80334542,0.59551333,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[6.512,69.993,-5.000],[0.00000000,0.79792296,0.60275945,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[6.527,69.922,-5.000],[0.00000000,0.79792296,0.60275945,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[6.559,69.771,-5.000],[0.00000000,0.79698243,0.60400249,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[6.687,69.169,-4.615],[0.00000000,0.79321580,0.60894063,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[6.869,68.422,-4.134],[0.00000000,0.78846076,0.61508505,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[7.052,67.674,-3.653],[0.00000000,0.78564569,0.61867669,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[7.248,66.929,-3.172],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,0.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,5.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,6.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.543,62.022,15.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_514()
    MoveL [[9.378,96.093,6.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.378,96.093,5.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.378,96.093,0.000],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.627,93.083,-1.888],[0.00000000,0.83429291,0.55132145,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.860,90.268,-3.653],[0.00000000,0.83314760,0.55305069,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.056,88.122,-5.000],[0.00000000,0.83227140,0.55436839,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_33, tBrush \WObj:=wCanvas;
    MoveL [[10.117,87.455,-5.000],[0.00000000,0.83199872,0.55477755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[10.148,87.113,-5.000],[0.00000000,0.83199872,0.55477755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[10.373,84.642,-5.000],[0.00000000,0.82922490,0.55891508,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.647,82.176,-5.000],[0.00000000,0.82643050,0.56303874,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[10.686,81.833,-5.000],[0.00000000,0.82643050,0.56303874,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[10.922,79.710,-5.000],[0.00000000,0.82274715,0.56840754,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.213,77.594,-5.000],[0.00000000,0.81902892,0.57375224,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[11.261,77.247,-5.000],[0.00000000,0.81902892,0.57375224,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[11.504,75.478,-5.000],[0.00000000,0.81391609,0.58098244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[11.811,73.719,-5.000],[0.00000000,0.80873944,0.58816709,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[11.987,72.707,-5.000],[0.00000000,0.80873944,0.58816709,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[12.117,71.959,-5.000],[0.00000000,0.80337532,0.59547301,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[12.261,71.275,-5.000],[0.00000000,0.79837948,0.60215463,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[12.274,71.216,-4.962],[0.00000000,0.79794520,0.60273001,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[12.293,71.127,-4.905],[0.00000000,0.79794520,0.60273001,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[12.431,70.473,-4.488],[0.00000000,0.79324834,0.60889824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[12.590,69.825,-4.070],[0.00000000,0.78850381,0.61502987,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[12.748,69.176,-3.653],[0.00000000,0.78566734,0.61864920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[12.918,68.531,-3.236],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,0.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,5.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,6.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[14.239,63.525,15.000],[0.00000000,0.78281425,0.62225545,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_515()
    MoveL [[47.633,154.722,6.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.633,154.722,5.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.633,154.722,0.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.604,156.879,-1.827],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.576,159.037,-3.653],[0.00000000,0.98437686,0.17607444,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.000,160.654,-5.000],[0.00000000,0.98378650,0.17934358,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.508,161.229,-5.000],[0.00000000,0.98357360,0.18050755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.213,162.030,-5.000],[0.00000000,0.98357360,0.18050755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[56.538,164.668,-5.000],[0.00000000,0.98174051,0.19022507,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.756,167.396,-5.000],[0.00000000,0.97981141,0.19992400,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[58.902,167.575,-5.000],[0.00000000,0.97981141,0.19992400,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[60.974,170.123,-5.000],[0.00000000,0.97750564,0.21090926,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.930,172.762,-5.000],[0.00000000,0.97507672,0.22186795,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[63.958,174.149,-5.000],[0.00000000,0.97507672,0.22186795,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[64.885,175.400,-5.000],[0.00000000,0.97293913,0.23106155,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[65.764,176.685,-5.000],[0.00000000,0.97071487,0.24023457,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[65.796,176.731,-5.000],[0.00000000,0.97071487,0.24023457,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[66.644,177.970,-5.000],[0.00000000,0.96904996,0.24686470,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[67.458,179.232,-5.000],[0.00000000,0.96733976,0.25348329,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[67.487,179.278,-5.000],[0.00000000,0.96733976,0.25348329,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[68.271,180.494,-5.000],[0.00000000,0.96545987,0.26055181,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[69.020,181.732,-5.000],[0.00000000,0.96352832,0.26760638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[69.047,181.778,-5.000],[0.00000000,0.96352832,0.26760638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[69.768,182.971,-5.000],[0.00000000,0.96140329,0.27514308,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[70.078,183.522,-5.000],[0.00000000,0.96041933,0.27855827,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[70.451,184.186,-4.524],[0.00000000,0.95921930,0.28266292,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[71.134,185.401,-3.653],[0.00000000,0.95804549,0.28661618,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[71.797,186.627,-2.782],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,0.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,5.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,6.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[73.914,190.542,15.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_516()
    MoveL [[51.982,150.748,6.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.982,150.748,5.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[51.982,150.748,0.000],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.953,152.906,-1.827],[0.00000000,0.98516013,0.17163775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.924,155.063,-3.653],[0.00000000,0.98437614,0.17607845,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.349,156.680,-5.000],[0.00000000,0.98378523,0.17935056,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.856,157.256,-5.000],[0.00000000,0.98357213,0.18051558,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.625,158.128,-5.000],[0.00000000,0.98357213,0.18051558,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[61.031,160.859,-5.000],[0.00000000,0.98173863,0.19023476,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.328,163.683,-5.000],[0.00000000,0.97980909,0.19993533,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[63.463,163.850,-5.000],[0.00000000,0.97980909,0.19993533,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[65.624,166.507,-5.000],[0.00000000,0.97750268,0.21092298,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.663,169.259,-5.000],[0.00000000,0.97507306,0.22188404,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[68.729,170.697,-5.000],[0.00000000,0.97507306,0.22188404,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[69.703,172.010,-5.000],[0.00000000,0.97293660,0.23107221,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[70.626,173.360,-5.000],[0.00000000,0.97071357,0.24023981,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[70.654,173.401,-5.000],[0.00000000,0.97071357,0.24023981,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[71.550,174.709,-5.000],[0.00000000,0.96904849,0.24687045,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[72.408,176.041,-5.000],[0.00000000,0.96733813,0.25348954,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[72.435,176.082,-5.000],[0.00000000,0.96733813,0.25348954,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[73.267,177.373,-5.000],[0.00000000,0.96545802,0.26055865,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_77, tBrush \WObj:=wCanvas;
    MoveL [[74.062,178.688,-5.000],[0.00000000,0.96352625,0.26761382,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[74.086,178.728,-5.000],[0.00000000,0.96352625,0.26761382,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_02, tBrush \WObj:=wCanvas;
    MoveL [[74.856,180.003,-5.000],[0.00000000,0.96140096,0.27515123,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_41, tBrush \WObj:=wCanvas;
    MoveL [[75.260,180.721,-5.000],[0.00000000,0.96020036,0.27931214,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[75.586,181.301,-4.584],[0.00000000,0.95921670,0.28267176,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[76.316,182.599,-3.653],[0.00000000,0.95804417,0.28662059,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[77.024,183.909,-2.722],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,0.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,5.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,6.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.096,187.741,15.000],[0.00000000,0.95685539,0.29056456,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_517()
    MoveL [[86.851,191.638,6.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.851,191.638,5.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.851,191.638,0.000],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.921,188.856,-1.863],[0.00000000,0.74767934,0.66405994,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.949,186.182,-3.653],[0.00000000,0.74423720,0.66791540,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.764,184.187,-5.000],[0.00000000,0.74163430,0.67080442,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[90.032,183.531,-5.000],[0.00000000,0.74077518,0.67175303,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[90.616,182.102,-5.000],[0.00000000,0.74077518,0.67175303,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[91.115,180.879,-5.000],[0.00000000,0.73484854,0.67823124,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_66, tBrush \WObj:=wCanvas;
    MoveL [[91.658,179.675,-5.000],[0.00000000,0.72886525,0.68465717,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[91.688,179.608,-5.000],[0.00000000,0.72886525,0.68465717,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[92.200,178.470,-5.000],[0.00000000,0.72429865,0.68948638,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[92.742,177.347,-5.000],[0.00000000,0.71970005,0.69428512,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[92.774,177.281,-5.000],[0.00000000,0.71970005,0.69428512,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[93.284,176.223,-5.000],[0.00000000,0.71454360,0.69959092,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_59, tBrush \WObj:=wCanvas;
    MoveL [[93.825,175.181,-5.000],[0.00000000,0.70934803,0.70485841,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[93.859,175.117,-5.000],[0.00000000,0.70934803,0.70485841,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[94.366,174.140,-5.000],[0.00000000,0.70349408,0.71070112,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[94.906,173.180,-5.000],[0.00000000,0.69759200,0.71649522,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[94.942,173.117,-5.000],[0.00000000,0.69759200,0.71649522,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[95.446,172.220,-5.000],[0.00000000,0.69090939,0.72294136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[95.983,171.343,-5.000],[0.00000000,0.68416721,0.72932519,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[96.020,171.281,-5.000],[0.00000000,0.68416721,0.72932519,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[96.520,170.465,-5.000],[0.00000000,0.67649620,0.73644612,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_48, tBrush \WObj:=wCanvas;
    MoveL [[97.054,169.671,-5.000],[0.00000000,0.66875109,0.74348637,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[97.093,169.612,-5.000],[0.00000000,0.66875109,0.74348637,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_04, tBrush \WObj:=wCanvas;
    MoveL [[97.587,168.876,-5.000],[0.00000000,0.65989802,0.75135517,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[98.115,168.165,-5.000],[0.00000000,0.65095238,0.75911856,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[98.332,167.873,-5.000],[0.00000000,0.65095238,0.75911856,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[98.395,167.788,-4.934],[0.00000000,0.65095238,0.75911856,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[98.643,167.453,-4.673],[0.00000000,0.64337539,0.76555085,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_25, tBrush \WObj:=wCanvas;
    MoveL [[98.905,167.129,-4.413],[0.00000000,0.63573484,0.77190752,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[98.916,167.115,-4.402],[0.00000000,0.63573484,0.77190752,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_01, tBrush \WObj:=wCanvas;
    MoveL [[99.166,166.804,-4.152],[0.00000000,0.63018310,0.77644656,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[99.426,166.500,-3.903],[0.00000000,0.62459896,0.78094567,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[99.685,166.197,-3.653],[0.00000000,0.62164946,0.78329557,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[99.949,165.897,-3.404],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,0.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,5.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,6.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.549,161.811,15.000],[0.00000000,0.61869113,0.78563432,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
