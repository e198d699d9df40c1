MODULE Bristle_P003
  ! bristle painting program Bristle: module 4 of 6: part 3, strokes 286..435; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part003()
    ! stroke 286: source stroke 78, grey70
    IF nLastStroke < 286 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[21.3608,26.2984,30.6762,0.0000,33.0254,188.6432],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_286;
      nLastStroke := 286;
    ENDIF
    ! stroke 287: source stroke 78, grey70
    IF nLastStroke < 287 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[246.944,191.548,15.000],[0.00000000,0.77960243,-0.62627475,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[21.5709,24.4985,33.4171,0.0000,32.0844,189.1225],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_287;
      nLastStroke := 287;
    ENDIF
    ! stroke 288: source stroke 58, grey70
    IF nLastStroke < 288 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[221.581,141.426,15.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.0747,30.8779,23.5031,0.0000,35.6189,225.4904],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_288;
      nLastStroke := 288;
    ENDIF
    ! stroke 289: source stroke 58, grey70
    IF nLastStroke < 289 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[16.0910,31.4873,22.5288,0.0000,35.9839,226.5067],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_289;
      nLastStroke := 289;
    ENDIF
    ! stroke 290: source stroke 58, grey70
    IF nLastStroke < 290 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[235.848,142.841,15.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.2422,31.3015,22.8263,0.0000,35.8722,227.6579],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_290;
      nLastStroke := 290;
    ENDIF
    ! stroke 291: source stroke 71, grey30
    IF nLastStroke < 291 THEN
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
      MoveAbsJ [[17.8595,13.1886,49.4035,0.0000,27.4079,217.3573],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_291;
      nLastStroke := 291;
    ENDIF
    ! stroke 292: source stroke 71, grey30
    IF nLastStroke < 292 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[198.120,249.900,15.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.2971,12.8130,49.8927,0.0000,27.2943,215.9210],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_292;
      nLastStroke := 292;
    ENDIF
    ! stroke 293: source stroke 71, grey30
    IF nLastStroke < 293 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[14.7093,12.4698,50.3370,0.0000,27.1932,214.3966],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_293;
      nLastStroke := 293;
    ENDIF
    ! stroke 294: source stroke 73, grey30
    IF nLastStroke < 294 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[118.200,119.393,15.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.0235,32.3924,21.0738,0.0000,36.5338,224.2592],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_294;
      nLastStroke := 294;
    ENDIF
    ! stroke 295: source stroke 73, grey30
    IF nLastStroke < 295 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.1035,32.1575,21.4522,0.0000,36.3902,225.3863],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_295;
      nLastStroke := 295;
    ENDIF
    ! stroke 296: source stroke 73, grey30
    IF nLastStroke < 296 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.352,117.100,15.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.1000,32.7685,20.4664,0.0000,36.7651,226.3827],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_296;
      nLastStroke := 296;
    ENDIF
    ! stroke 297: source stroke 64, grey30
    IF nLastStroke < 297 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[46.306,97.946,15.000],[0.00000000,0.23968108,-0.97085168,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.0744,37.1989,13.1990,0.0000,39.6021,231.1901],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_297;
      nLastStroke := 297;
    ENDIF
    ! stroke 298: source stroke 64, grey30
    IF nLastStroke < 298 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.6760,38.3944,11.2051,0.0000,40.4006,123.7462],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_298;
      nLastStroke := 298;
    ENDIF
    ! stroke 299: source stroke 64, grey30
    IF nLastStroke < 299 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[44.226,83.762,15.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.9821,39.6425,9.1096,0.0000,41.2479,123.4401],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_299;
      nLastStroke := 299;
    ENDIF
    ! stroke 300: source stroke 72, grey50
    IF nLastStroke < 300 THEN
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
      MoveAbsJ [[-16.4782,42.5090,4.2479,0.0000,43.2431,173.1251],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_300;
      nLastStroke := 300;
    ENDIF
    ! stroke 301: source stroke 72, grey50
    IF nLastStroke < 301 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,87.675,15.000],[0.00000000,0.64324208,-0.76566287,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.8524,40.8288,7.1056,0.0000,42.0655,173.0796],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_301;
      nLastStroke := 301;
    ENDIF
    ! stroke 302: source stroke 72, grey50
    IF nLastStroke < 302 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,97.570,15.000],[0.00000000,0.64991980,-0.76000280,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.2425,39.1882,9.8739,0.0000,40.9379,171.6864],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_302;
      nLastStroke := 302;
    ENDIF
    ! stroke 303: source stroke 118, grey50
    IF nLastStroke < 303 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[17.990,83.425,15.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.4067,40.7017,7.3209,0.0000,41.9774,200.3236],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_303;
      nLastStroke := 303;
    ENDIF
    ! stroke 304: source stroke 118, grey50
    IF nLastStroke < 304 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[25.216,81.035,15.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-13.3964,40.8038,7.1481,0.0000,42.0482,201.3339],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_304;
      nLastStroke := 304;
    ENDIF
    ! stroke 305: source stroke 118, grey50
    IF nLastStroke < 305 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.5525,40.0627,8.4011,0.0000,41.5362,130.0202],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_305;
      nLastStroke := 305;
    ENDIF
    ! stroke 306: source stroke 67, grey50
    IF nLastStroke < 306 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[18.920,143.888,15.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.5880,30.9141,23.4455,0.0000,35.6405,139.3917],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_306;
      nLastStroke := 306;
    ENDIF
    ! stroke 307: source stroke 67, grey50
    IF nLastStroke < 307 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[26.465,144.894,15.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.5084,30.4200,24.2325,0.0000,35.3476,140.4713],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_307;
      nLastStroke := 307;
    ENDIF
    ! stroke 308: source stroke 67, grey50
    IF nLastStroke < 308 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-14.3786,30.7753,23.6668,0.0000,35.5579,213.7587],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_308;
      nLastStroke := 308;
    ENDIF
    ! stroke 309: source stroke 56, grey50
    IF nLastStroke < 309 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,60.521,15.000],[0.00000000,0.28297663,-0.95912680,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.8652,45.5271,-0.9388,0.0000,45.4117,221.2590],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_309;
      nLastStroke := 309;
    ENDIF
    ! stroke 310: source stroke 56, grey50
    IF nLastStroke < 310 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,53.350,15.000],[0.00000000,0.29632895,-0.95508594,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.6230,46.8267,-3.1917,0.0000,46.3650,219.9025],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_310;
      nLastStroke := 310;
    ENDIF
    ! stroke 311: source stroke 56, grey50
    IF nLastStroke < 311 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-15.3879,48.1563,-5.5079,0.0000,47.3517,292.2956],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_311;
      nLastStroke := 311;
    ENDIF
    ! stroke 312: source stroke 77, grey50
    IF nLastStroke < 312 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[56.889,28.774,15.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.2246,49.2229,-7.3739,0.0000,48.1510,139.9309],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_312;
      nLastStroke := 312;
    ENDIF
    ! stroke 313: source stroke 77, grey50
    IF nLastStroke < 313 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[57.212,36.379,15.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.3186,47.7405,-4.7824,0.0000,47.0419,139.8369],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_313;
      nLastStroke := 313;
    ENDIF
    ! stroke 314: source stroke 77, grey50
    IF nLastStroke < 314 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-7.7991,46.5289,-2.6745,0.0000,46.1456,140.3563],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_314;
      nLastStroke := 314;
    ENDIF
    ! stroke 315: source stroke 92, grey50
    IF nLastStroke < 315 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[115.839,21.640,15.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.0971,49.6864,-8.1868,0.0000,48.5004,187.9413],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_315;
      nLastStroke := 315;
    ENDIF
    ! stroke 316: source stroke 92, grey50
    IF nLastStroke < 316 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[119.200,18.797,15.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.6906,50.2478,-9.1732,0.0000,48.9254,188.3479],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_316;
      nLastStroke := 316;
    ENDIF
    ! stroke 317: source stroke 92, grey50
    IF nLastStroke < 317 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[123.601,18.726,15.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.1666,50.2555,-9.1868,0.0000,48.9313,188.8719],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_317;
      nLastStroke := 317;
    ENDIF
    ! stroke 318: source stroke 90, grey50
    IF nLastStroke < 318 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[15.8846,38.9746,10.2327,0.0000,40.7928,130.2359],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_318;
      nLastStroke := 318;
    ENDIF
    ! stroke 319: source stroke 90, grey50
    IF nLastStroke < 319 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[247.485,97.231,15.000],[0.00000000,0.97750566,-0.21090917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.9149,39.1220,9.9851,0.0000,40.8929,131.2662],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_319;
      nLastStroke := 319;
    ENDIF
    ! stroke 320: source stroke 90, grey50
    IF nLastStroke < 320 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,107.325,15.000],[0.00000000,0.97498125,-0.22228711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.6445,37.6008,12.5302,0.0000,39.8691,133.3313],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_320;
      nLastStroke := 320;
    ENDIF
    ! stroke 321: source stroke 74, grey50
    IF nLastStroke < 321 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,217.841,15.000],[0.00000000,0.91803666,-0.39649552,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[23.8769,20.7768,38.9268,0.0000,30.2964,160.5955],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_321;
      nLastStroke := 321;
    ENDIF
    ! stroke 322: source stroke 74, grey50
    IF nLastStroke < 322 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[23.3406,21.8562,37.3518,0.0000,30.7920,87.8835],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_322;
      nLastStroke := 322;
    ENDIF
    ! stroke 323: source stroke 74, grey50
    IF nLastStroke < 323 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,203.264,15.000],[0.00000000,0.97642574,0.21585359,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[22.8269,22.9355,35.7578,0.0000,31.3067,87.8957],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_323;
      nLastStroke := 323;
    ENDIF
    ! stroke 324: source stroke 60, grey50
    IF nLastStroke < 324 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[47.057,249.900,15.000],[0.00000000,0.96835512,-0.24957637,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.3095,13.0520,49.5817,0.0000,27.3663,101.5954],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_324;
      nLastStroke := 324;
    ENDIF
    ! stroke 325: source stroke 60, grey50
    IF nLastStroke < 325 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-6.7892,11.3062,51.8249,0.0000,26.8689,110.5851],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_325;
      nLastStroke := 325;
    ENDIF
    ! stroke 326: source stroke 60, grey50
    IF nLastStroke < 326 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[105.030,244.346,15.000],[0.00000000,0.97287108,-0.23134791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-4.4665,12.1000,50.8130,0.0000,27.0870,112.2864],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_326;
      nLastStroke := 326;
    ENDIF
    ! stroke 327: source stroke 66, grey50
    IF nLastStroke < 327 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-17.9974,17.1506,44.0693,0.0000,28.7800,180.8079],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_327;
      nLastStroke := 327;
    ENDIF
    ! stroke 328: source stroke 66, grey50
    IF nLastStroke < 328 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[28.914,227.958,15.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-19.4533,17.5041,43.5786,0.0000,28.9173,179.3521],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_328;
      nLastStroke := 328;
    ENDIF
    ! stroke 329: source stroke 66, grey50
    IF nLastStroke < 329 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[22.829,223.385,15.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-20.2723,18.5496,42.1133,0.0000,29.3370,178.5331],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_329;
      nLastStroke := 329;
    ENDIF
    ! stroke 330: source stroke 79, grey70
    IF nLastStroke < 330 THEN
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
      MoveAbsJ [[-15.0786,24.4793,33.4460,0.0000,32.0747,106.7542],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_330;
      nLastStroke := 330;
    ENDIF
    ! stroke 331: source stroke 79, grey70
    IF nLastStroke < 331 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[35.663,186.812,15.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.9209,23.5351,34.8644,0.0000,31.6006,105.9120],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_331;
      nLastStroke := 331;
    ENDIF
    ! stroke 332: source stroke 79, grey70
    IF nLastStroke < 332 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[81.4976,35.9594,9.5864,0.0000,44.4542,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-15.9333,22.3109,36.6825,0.0000,31.0066,105.8996],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_332;
      nLastStroke := 332;
    ENDIF
    ! stroke 333: source stroke 93, grey70
    IF nLastStroke < 333 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[152.076,179.708,15.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[4.8321,22.8525,35.8811,0.0000,31.2664,107.4081],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_333;
      nLastStroke := 333;
    ENDIF
    ! stroke 334: source stroke 93, grey70
    IF nLastStroke < 334 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[146.871,185.261,15.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.9750,21.8964,37.2927,0.0000,30.8109,106.5510],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_334;
      nLastStroke := 334;
    ENDIF
    ! stroke 335: source stroke 93, grey70
    IF nLastStroke < 335 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[146.359,192.856,15.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.9780,20.6664,39.0867,0.0000,30.2469,106.5540],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_335;
      nLastStroke := 335;
    ENDIF
    ! stroke 336: source stroke 81, grey70
    IF nLastStroke < 336 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[11.3932,18.2717,42.5048,0.0000,29.2235,153.0472],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_336;
      nLastStroke := 336;
    ENDIF
    ! stroke 337: source stroke 81, grey70
    IF nLastStroke < 337 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[189.977,215.434,15.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.8623,18.0594,42.8028,0.0000,29.1378,154.5163],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_337;
      nLastStroke := 337;
    ENDIF
    ! stroke 338: source stroke 81, grey70
    IF nLastStroke < 338 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[197.241,213.161,15.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.1361,18.6995,41.9017,0.0000,29.3988,155.7901],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_338;
      nLastStroke := 338;
    ENDIF
    ! stroke 339: source stroke 63, grey10
    IF nLastStroke < 339 THEN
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
      MoveAbsJ [[14.5455,38.9354,10.2984,0.0000,40.7662,143.0645],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_339;
      nLastStroke := 339;
    ENDIF
    ! stroke 340: source stroke 63, grey10
    IF nLastStroke < 340 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[232.708,86.293,15.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.5929,40.2481,8.0881,0.0000,41.6638,143.1119],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_340;
      nLastStroke := 340;
    ENDIF
    ! stroke 341: source stroke 63, grey10
    IF nLastStroke < 341 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[229.846,79.240,15.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.9921,41.3201,6.2724,0.0000,42.4075,142.5111],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_341;
      nLastStroke := 341;
    ENDIF
    ! stroke 342: source stroke 83, grey10
    IF nLastStroke < 342 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[3.9115,29.3551,25.9184,0.0000,34.7265,124.6872],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_342;
      nLastStroke := 342;
    ENDIF
    ! stroke 343: source stroke 83, grey10
    IF nLastStroke < 343 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[149.385,133.032,15.000],[0.00000000,0.96415171,-0.26535161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.8017,30.2993,24.4243,0.0000,35.2765,124.5774],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_343;
      nLastStroke := 343;
    ENDIF
    ! stroke 344: source stroke 112, grey10
    IF nLastStroke < 344 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,17.650,15.000],[0.00000000,0.86672268,-0.49879034,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.5174,53.8214,-15.4921,0.0000,51.6707,135.3226],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_344;
      nLastStroke := 344;
    ENDIF
    ! stroke 345: source stroke 112, grey10
    IF nLastStroke < 345 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,25.450,15.000],[0.00000000,0.83640012,-0.54811937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.7456,52.2030,-12.6221,0.0000,50.4191,141.7305],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_345;
      nLastStroke := 345;
    ENDIF
    ! stroke 346: source stroke 112, grey10
    IF nLastStroke < 346 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,33.544,15.000],[0.00000000,0.84583507,-0.53344450,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.9901,50.5829,-9.7628,0.0000,49.1799,139.4869],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_346;
      nLastStroke := 346;
    ENDIF
    ! stroke 347: source stroke 119, grey30
    IF nLastStroke < 347 THEN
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
      MoveAbsJ [[-10.4318,49.2317,-7.3894,0.0000,48.1576,173.8168],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_347;
      nLastStroke := 347;
    ENDIF
    ! stroke 348: source stroke 119, grey30
    IF nLastStroke < 348 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[42.370,29.152,15.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.9536,49.6055,-8.0449,0.0000,48.4394,174.2949],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_348;
      nLastStroke := 348;
    ENDIF
    ! stroke 349: source stroke 119, grey30
    IF nLastStroke < 349 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[46.761,29.448,15.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.4402,49.3997,-7.6838,0.0000,48.2841,174.8083],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_349;
      nLastStroke := 349;
    ENDIF
    ! stroke 350: source stroke 146, grey30
    IF nLastStroke < 350 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[0.100,101.259,15.000],[0.00000000,0.95215491,-0.30561581,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.3924,38.5847,10.8865,0.0000,40.5289,108.1980],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_350;
      nLastStroke := 350;
    ENDIF
    ! stroke 351: source stroke 146, grey30
    IF nLastStroke < 351 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[0.100,114.245,15.000],[0.00000000,0.95019529,-0.31165510,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.9409,36.4906,14.3740,0.0000,39.1354,108.3771],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_351;
      nLastStroke := 351;
    ENDIF
    ! stroke 352: source stroke 86, grey30
    IF nLastStroke < 352 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[34.526,67.208,15.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.8074,42.8342,3.6922,0.0000,43.4736,99.5805],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_352;
      nLastStroke := 352;
    ENDIF
    ! stroke 353: source stroke 86, grey30
    IF nLastStroke < 353 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.1771,43.4363,2.6613,0.0000,43.9024,122.2823],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_353;
      nLastStroke := 353;
    ENDIF
    ! stroke 354: source stroke 86, grey30
    IF nLastStroke < 354 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[30.020,60.248,15.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.1878,44.2366,1.2870,0.0000,44.4764,99.2001],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_354;
      nLastStroke := 354;
    ENDIF
    ! stroke 355: source stroke 122, grey30
    IF nLastStroke < 355 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[173.634,66.703,15.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.4042,41.7421,5.5550,0.0000,42.7029,68.7720],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_355;
      nLastStroke := 355;
    ENDIF
    ! stroke 356: source stroke 122, grey30
    IF nLastStroke < 356 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[173.361,62.310,15.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.3052,42.5130,4.2411,0.0000,43.2459,68.6730],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_356;
      nLastStroke := 356;
    ENDIF
    ! stroke 357: source stroke 122, grey30
    IF nLastStroke < 357 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[175.933,58.738,15.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.5842,43.2018,3.0632,0.0000,43.7350,68.9520],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_357;
      nLastStroke := 357;
    ENDIF
    ! stroke 358: source stroke 91, grey50
    IF nLastStroke < 358 THEN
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
      MoveAbsJ [[14.6292,38.0432,11.7921,0.0000,40.1647,3.1311],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_358;
      nLastStroke := 358;
    ENDIF
    ! stroke 359: source stroke 91, grey50
    IF nLastStroke < 359 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[236.455,102.340,15.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.6570,37.7573,12.2693,0.0000,39.9734,4.1588],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_359;
      nLastStroke := 359;
    ENDIF
    ! stroke 360: source stroke 91, grey50
    IF nLastStroke < 360 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[239.401,109.358,15.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.3229,36.7555,13.9351,0.0000,39.3094,4.8248],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_360;
      nLastStroke := 360;
    ENDIF
    ! stroke 361: source stroke 132, grey50
    IF nLastStroke < 361 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[141.562,162.731,15.000],[0.00000000,0.76089469,0.64887539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.8114,25.4596,31.9593,0.0000,32.5811,11.8977],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_361;
      nLastStroke := 361;
    ENDIF
    ! stroke 362: source stroke 132, grey50
    IF nLastStroke < 362 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.8549,25.7263,31.5525,0.0000,32.7212,-44.6911],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_362;
      nLastStroke := 362;
    ENDIF
    ! stroke 363: source stroke 76, grey50
    IF nLastStroke < 363 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[150.594,115.137,15.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.8047,33.2174,19.7394,0.0000,37.0432,-26.2750],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_363;
      nLastStroke := 363;
    ENDIF
    ! stroke 364: source stroke 76, grey50
    IF nLastStroke < 364 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[143.733,118.431,15.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.8106,32.6144,20.7154,0.0000,36.6702,-27.2691],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_364;
      nLastStroke := 364;
    ENDIF
    ! stroke 365: source stroke 76, grey50
    IF nLastStroke < 365 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.6938,32.8603,20.3179,0.0000,36.8218,-28.3860],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_365;
      nLastStroke := 365;
    ENDIF
    ! stroke 366: source stroke 138, grey50
    IF nLastStroke < 366 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[79.056,36.860,15.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-5.6653,47.1375,-3.7321,0.0000,46.5946,1.4546],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_366;
      nLastStroke := 366;
    ENDIF
    ! stroke 367: source stroke 138, grey50
    IF nLastStroke < 367 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[71.545,35.628,15.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-6.5666,47.5260,-4.4085,0.0000,46.8825,0.5533],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_367;
      nLastStroke := 367;
    ENDIF
    ! stroke 368: source stroke 138, grey50
    IF nLastStroke < 368 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[66.512,29.918,15.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.0923,48.7456,-6.5380,0.0000,47.7924,0.0275],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_368;
      nLastStroke := 368;
    ENDIF
    ! stroke 369: source stroke 100, grey50
    IF nLastStroke < 369 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-3.7937,54.4241,-16.5642,0.0000,52.1402,-21.4880],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_369;
      nLastStroke := 369;
    ENDIF
    ! stroke 370: source stroke 100, grey50
    IF nLastStroke < 370 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[100.154,0.100,15.000],[0.00000000,0.58228859,0.81298217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-2.8454,54.3177,-16.3749,0.0000,52.0572,-21.6220],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_370;
      nLastStroke := 370;
    ENDIF
    ! stroke 371: source stroke 126, grey50
    IF nLastStroke < 371 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[31.706,29.162,15.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.2076,49.9963,-8.7311,0.0000,48.7348,-41.4731],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_371;
      nLastStroke := 371;
    ENDIF
    ! stroke 372: source stroke 126, grey50
    IF nLastStroke < 372 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[38.579,25.890,15.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.3305,50.3865,-9.4172,0.0000,49.0307,-40.5960],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_372;
      nLastStroke := 372;
    ENDIF
    ! stroke 373: source stroke 126, grey50
    IF nLastStroke < 373 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-9.4996,49.7682,-8.3305,0.0000,48.5623,-39.7651],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_373;
      nLastStroke := 373;
    ENDIF
    ! stroke 374: source stroke 52, grey50
    IF nLastStroke < 374 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[69.342,94.633,15.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.8179,37.1125,13.3426,0.0000,39.5449,-32.1965],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_374;
      nLastStroke := 374;
    ENDIF
    ! stroke 375: source stroke 52, grey50
    IF nLastStroke < 375 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[65.630,92.269,15.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.2847,37.5958,12.5384,0.0000,39.8658,-32.6633],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_375;
      nLastStroke := 375;
    ENDIF
    ! stroke 376: source stroke 52, grey50
    IF nLastStroke < 376 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[61.259,92.790,15.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.8963,37.6190,12.4997,0.0000,39.8812,-33.2750],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_376;
      nLastStroke := 376;
    ENDIF
    ! stroke 377: source stroke 80, grey50
    IF nLastStroke < 377 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-16.7813,24.0691,34.0638,0.0000,31.8671,-68.2280],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_377;
      nLastStroke := 377;
    ENDIF
    ! stroke 378: source stroke 80, grey50
    IF nLastStroke < 378 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[37.600,184.436,15.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.4809,23.8182,34.4405,0.0000,31.7413,-66.9276],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_378;
      nLastStroke := 378;
    ENDIF
    ! stroke 379: source stroke 80, grey50
    IF nLastStroke < 379 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[43.833,188.804,15.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.6183,22.8803,35.8398,0.0000,31.2799,-66.0650],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_379;
      nLastStroke := 379;
    ENDIF
    ! stroke 380: source stroke 205, grey50
    IF nLastStroke < 380 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[21.071,118.435,15.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.2363,34.8237,17.1201,0.0000,38.0562,-32.5311],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_380;
      nLastStroke := 380;
    ENDIF
    ! stroke 381: source stroke 205, grey50
    IF nLastStroke < 381 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[26.863,117.359,15.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.3847,34.7508,17.2396,0.0000,38.0096,-31.6795],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_381;
      nLastStroke := 381;
    ENDIF
    ! stroke 382: source stroke 102, grey50
    IF nLastStroke < 382 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,63.633,15.000],[0.00000000,0.39421525,0.91901814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.9726,44.9716,0.0208,0.0000,45.0077,-59.5385],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_382;
      nLastStroke := 382;
    ENDIF
    ! stroke 383: source stroke 102, grey50
    IF nLastStroke < 383 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-15.8013,45.8634,-1.5208,0.0000,45.6574,-58.2899],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_383;
      nLastStroke := 383;
    ENDIF
    ! stroke 384: source stroke 102, grey50
    IF nLastStroke < 384 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,53.266,15.000],[0.00000000,0.49234498,0.87040015,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.6202,46.8422,-3.2186,0.0000,46.3765,-46.6305],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_384;
      nLastStroke := 384;
    ENDIF
    ! stroke 385: source stroke 188, grey30
    IF nLastStroke < 385 THEN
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
      MoveAbsJ [[-14.4550,44.9643,0.0333,0.0000,45.0024,-61.6812],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_385;
      nLastStroke := 385;
    ENDIF
    ! stroke 386: source stroke 188, grey30
    IF nLastStroke < 386 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[6.155,58.559,15.000],[0.00000000,0.36466341,0.93113941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.0680,45.5786,-1.0279,0.0000,45.4493,-62.2943],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_386;
      nLastStroke := 386;
    ENDIF
    ! stroke 387: source stroke 248, grey30
    IF nLastStroke < 387 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[29.677,0.100,15.000],[0.00000000,0.39272421,0.91965629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.7958,56.2155,-19.7612,0.0000,53.5458,-54.5476],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_387;
      nLastStroke := 387;
    ENDIF
    ! stroke 388: source stroke 248, grey30
    IF nLastStroke < 388 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[35.786,0.100,15.000],[0.00000000,0.37661969,0.92636796,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.1187,55.9594,-19.3033,0.0000,53.3439,-55.8697],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_388;
      nLastStroke := 388;
    ENDIF
    ! stroke 389: source stroke 165, grey30
    IF nLastStroke < 389 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[5.233,34.163,15.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.4185,50.1970,-9.0840,0.0000,48.8869,-59.4525],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_389;
      nLastStroke := 389;
    ENDIF
    ! stroke 390: source stroke 165, grey30
    IF nLastStroke < 390 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[3.496,28.534,15.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.4515,51.4009,-11.2046,0.0000,49.8038,-59.4855],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_390;
      nLastStroke := 390;
    ENDIF
    ! stroke 391: source stroke 94, grey30
    IF nLastStroke < 391 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.1521,53.0571,-14.1351,0.0000,51.0780,-2.0580],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_391;
      nLastStroke := 391;
    ENDIF
    ! stroke 392: source stroke 94, grey30
    IF nLastStroke < 392 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[130.164,3.141,15.000],[0.00000000,0.69333816,0.72061237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.5955,53.5226,-14.9612,0.0000,51.4386,-1.6146],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_392;
      nLastStroke := 392;
    ENDIF
    ! stroke 393: source stroke 94, grey30
    IF nLastStroke < 393 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[134.495,3.930,15.000],[0.00000000,0.82344032,0.56740290,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.0965,53.3657,-14.6826,0.0000,51.3169,21.9579],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_393;
      nLastStroke := 393;
    ENDIF
    ! stroke 394: source stroke 85, grey30
    IF nLastStroke < 394 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.252,108.353,15.000],[0.00000000,0.98987506,0.14194142,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.0608,34.2038,18.1343,0.0000,37.6620,74.7404],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_394;
      nLastStroke := 394;
    ENDIF
    ! stroke 395: source stroke 85, grey30
    IF nLastStroke < 395 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,35.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.3136,34.8721,17.0408,0.0000,38.0871,98.0646],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_395;
      nLastStroke := 395;
    ENDIF
    ! stroke 396: source stroke 85, grey30
    IF nLastStroke < 396 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.943,100.092,15.000],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.1379,35.5744,15.8869,0.0000,38.5387,97.8890],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_396;
      nLastStroke := 396;
    ENDIF
    ! stroke 397: source stroke 113, grey30
    IF nLastStroke < 397 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[28.340,214.803,15.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-18.7228,19.5700,40.6643,0.0000,29.7658,103.5146],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_397;
      nLastStroke := 397;
    ENDIF
    ! stroke 398: source stroke 113, grey30
    IF nLastStroke < 398 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[32.276,216.772,15.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-18.1275,19.0627,41.3870,0.0000,29.5503,104.1098],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_398;
      nLastStroke := 398;
    ENDIF
    ! stroke 399: source stroke 113, grey30
    IF nLastStroke < 399 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[34.075,220.789,15.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-18.0378,18.3469,42.3990,0.0000,29.2541,104.1995],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_399;
      nLastStroke := 399;
    ENDIF
    ! stroke 400: source stroke 147, grey10
    IF nLastStroke < 400 THEN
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
      MoveAbsJ [[-23.5173,14.8827,47.1611,0.0000,27.9563,148.2519],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_400;
      nLastStroke := 400;
    ENDIF
    ! stroke 401: source stroke 147, grey10
    IF nLastStroke < 401 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[9.967,249.900,15.000],[0.00000000,0.75725124,-0.65312369,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-24.7000,15.3075,46.5895,0.0000,28.1029,146.8551],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_401;
      nLastStroke := 401;
    ENDIF
    ! stroke 402: source stroke 200, grey10
    IF nLastStroke < 402 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,240.598,15.000],[0.00000000,0.61889320,-0.78547515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-25.7104,17.4041,43.7177,0.0000,28.8783,167.8189],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_402;
      nLastStroke := 402;
    ENDIF
    ! stroke 403: source stroke 200, grey10
    IF nLastStroke < 403 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[3.591,249.900,15.000],[0.00000000,0.91573822,-0.40177545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-25.8938,15.7631,45.9727,0.0000,28.2641,111.4846],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_403;
      nLastStroke := 403;
    ENDIF
    ! stroke 404: source stroke 75, grey10
    IF nLastStroke < 404 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,179.033,15.000],[0.00000000,0.96988596,-0.24355949,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.2628,26.5400,30.3047,0.0000,33.1553,96.9306],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_404;
      nLastStroke := 404;
    ENDIF
    ! stroke 405: source stroke 75, grey10
    IF nLastStroke < 405 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,194.300,15.000],[0.00000000,0.96934595,-0.24569987,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-22.2235,24.2656,33.7682,0.0000,31.9662,96.2229],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_405;
      nLastStroke := 405;
    ENDIF
    ! stroke 406: source stroke 75, grey10
    IF nLastStroke < 406 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-22.5469,22.4745,36.4409,0.0000,31.0846,95.6193],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_406;
      nLastStroke := 406;
    ENDIF
    ! stroke 407: source stroke 88, grey10
    IF nLastStroke < 407 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[1.084,178.207,15.000],[0.00000000,0.99889565,0.04698394,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.0607,26.6066,30.2022,0.0000,33.1912,63.5534],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-20.6451,24.3412,33.6543,0.0000,32.0045,243.9690],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        GoEntry [[178.084,67.211,15.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.9927,41.7449,5.5503,0.0000,42.7048,183.2771],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_415;
      nLastStroke := 415;
    ENDIF
    ! stroke 416: source stroke 127, grey10
    IF nLastStroke < 416 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[185.509,65.535,15.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[7.9287,42.2107,4.7569,0.0000,43.0324,184.2131],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_416;
      nLastStroke := 416;
    ENDIF
    ! stroke 417: source stroke 127, grey10
    IF nLastStroke < 417 THEN
      IF bResume THEN
        ResumeAt [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[8.4193,43.3950,2.7322,0.0000,43.8728,256.8613],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_417;
      nLastStroke := 417;
    ENDIF
    ! stroke 418: source stroke 133, grey10
    IF nLastStroke < 418 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[151.208,10.740,15.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.0662,52.0454,-12.3433,0.0000,50.2979,256.0329],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_418;
      nLastStroke := 418;
    ENDIF
    ! stroke 419: source stroke 133, grey10
    IF nLastStroke < 419 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[147.054,14.916,15.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.6031,51.1353,-10.7361,0.0000,49.6008,255.5697],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_419;
      nLastStroke := 419;
    ENDIF
    ! stroke 420: source stroke 134, grey10
    IF nLastStroke < 420 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[184.578,83.705,15.000],[0.00000000,0.22103730,-0.97526535,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[8.1445,39.0456,10.1134,0.0000,40.8410,252.6046],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[15.2832,48.7723,-6.5848,0.0000,47.8125,178.0391],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_423;
      nLastStroke := 423;
    ENDIF
    ! stroke 424: source stroke 136, grey50
    IF nLastStroke < 424 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,50.970,15.000],[0.00000000,0.98917325,-0.14675243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[15.5442,47.2645,-3.9531,0.0000,46.6886,122.4217],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_424;
      nLastStroke := 424;
    ENDIF
    ! stroke 425: source stroke 152, grey50
    IF nLastStroke < 425 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[112.413,103.784,15.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.8196,34.9810,16.8621,0.0000,38.1568,118.5011],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_425;
      nLastStroke := 425;
    ENDIF
    ! stroke 426: source stroke 152, grey50
    IF nLastStroke < 426 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[117.416,106.894,15.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.1052,34.4456,17.7392,0.0000,37.8153,119.2155],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_426;
      nLastStroke := 426;
    ENDIF
    ! stroke 427: source stroke 128, grey50
    IF nLastStroke < 427 THEN
      IF bResume THEN
        ResumeAt [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[71.0042,48.8418,9.8629,0.0000,31.2953,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey50;
      Wipe_grey50;
      MoveAbsJ [[71.0042,35.9512,9.5996,0.0000,44.4492,40.0362],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
  ENDPROC
  PROC Stroke_286()
    MoveL [[249.900,180.650,6.000],[0.00000000,0.78107161,-0.62444146,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,180.650,5.000],[0.00000000,0.78107161,-0.62444146,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,180.650,0.000],[0.00000000,0.78107161,-0.62444146,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.251,179.147,-1.024],[0.00000000,0.78107161,-0.62444146,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[248.605,177.651,-2.042],[0.00000000,0.76922801,-0.63897439,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[247.849,176.209,-3.060],[0.00000000,0.75711403,-0.65328274,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[247.093,174.766,-4.078],[0.00000000,0.74912376,-0.66243007,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[246.345,173.493,-5.000],[0.00000000,0.74160075,-0.67084151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[245.463,171.994,-5.000],[0.00000000,0.73261343,-0.68064497,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[243.717,169.335,-5.000],[0.00000000,0.71528774,-0.69883006,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.854,166.789,-5.000],[0.00000000,0.69720926,-0.71686766,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.875,164.357,-5.000],[0.00000000,0.67845891,-0.73463835,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.778,162.038,-5.000],[0.00000000,0.65913436,-0.75202520,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.564,159.832,-5.000],[0.00000000,0.63934736,-0.76891804,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.233,157.739,-5.000],[0.00000000,0.61922013,-0.78521744,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.785,155.760,-5.000],[0.00000000,0.59888105,-0.80083799,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.221,153.894,-5.000],[0.00000000,0.57846010,-0.81571068,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.539,152.141,-5.000],[0.00000000,0.55808432,-0.82978424,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.740,150.501,-5.000],[0.00000000,0.53787381,-0.84302537,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.825,148.975,-5.000],[0.00000000,0.52283130,-0.85243617,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.850,147.505,-5.000],[0.00000000,0.52137475,-0.85332782,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,0.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,5.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,6.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,15.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_287()
    MoveL [[246.944,191.548,6.000],[0.00000000,0.77960243,-0.62627475,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.944,191.548,5.000],[0.00000000,0.77960243,-0.62627475,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.944,191.548,0.000],[0.00000000,0.77960243,-0.62627475,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.737,184.219,-5.000],[0.00000000,0.77629676,-0.63036762,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.433,183.523,-5.000],[0.00000000,0.77598203,-0.63075502,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[242.178,180.827,-5.000],[0.00000000,0.76478153,-0.64428969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.826,178.246,-5.000],[0.00000000,0.74913005,-0.66242295,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.375,175.777,-5.000],[0.00000000,0.73261912,-0.68063884,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.827,173.420,-5.000],[0.00000000,0.71529250,-0.69882519,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.180,171.170,-5.000],[0.00000000,0.69721278,-0.71686425,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.434,169.025,-5.000],[0.00000000,0.67846091,-0.73463651,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.587,166.982,-5.000],[0.00000000,0.65913464,-0.75202495,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.638,165.040,-5.000],[0.00000000,0.63934583,-0.76891931,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.584,163.195,-5.000],[0.00000000,0.61921680,-0.78522007,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.422,161.447,-5.000],[0.00000000,0.59887605,-0.80084173,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.150,159.794,-5.000],[0.00000000,0.57845364,-0.81571526,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.766,158.236,-5.000],[0.00000000,0.55807670,-0.82978937,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.266,156.771,-5.000],[0.00000000,0.53786533,-0.84303077,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.649,155.401,-5.000],[0.00000000,0.52282688,-0.85243889,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.969,155.065,-5.000],[0.00000000,0.52239692,-0.85270244,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,0.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,5.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,6.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,15.000],[0.00000000,0.51785692,-0.85546725,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_288()
    MoveL [[221.581,141.426,6.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.581,141.426,5.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.581,141.426,0.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[220.792,149.387,-5.000],[0.00000000,0.49677447,-0.86787967,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[220.717,150.143,-5.000],[0.00000000,0.49676679,-0.86788407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[219.253,164.968,-5.000],[0.00000000,0.49648589,-0.86804479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.879,179.007,-5.000],[0.00000000,0.49607847,-0.86827769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.595,192.262,-5.000],[0.00000000,0.49562087,-0.86853898,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.401,204.731,-5.000],[0.00000000,0.49510318,-0.86883418,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.298,216.415,-5.000],[0.00000000,0.49451275,-0.86917037,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.284,227.315,-5.000],[0.00000000,0.49383306,-0.86955673,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.361,237.430,-5.000],[0.00000000,0.49326401,-0.86987965,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[212.293,238.186,-5.000],[0.00000000,0.49324629,-0.86988970,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,0.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,5.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,6.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[211.573,246.153,15.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_289()
    MoveL [[228.967,139.587,6.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.967,139.587,5.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.967,139.587,0.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.177,147.548,-5.000],[0.00000000,0.49679278,-0.86786919,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.850,150.850,-5.000],[0.00000000,0.49676679,-0.86788407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.387,165.669,-5.000],[0.00000000,0.49648590,-0.86804479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.013,179.702,-5.000],[0.00000000,0.49607848,-0.86827769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.730,192.949,-5.000],[0.00000000,0.49562087,-0.86853898,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.537,205.409,-5.000],[0.00000000,0.49510319,-0.86883418,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.435,217.084,-5.000],[0.00000000,0.49451276,-0.86917037,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.422,227.973,-5.000],[0.00000000,0.49383308,-0.86955672,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.500,238.075,-5.000],[0.00000000,0.49326402,-0.86987965,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.201,241.380,-5.000],[0.00000000,0.49320406,-0.86991365,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,0.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,5.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,6.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[218.482,249.347,15.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_290()
    MoveL [[235.848,142.841,6.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.848,142.841,5.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[235.848,142.841,0.000],[0.00000000,0.49685544,-0.86783332,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[235.058,150.802,-5.000],[0.00000000,0.49677447,-0.86787967,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[234.983,151.557,-5.000],[0.00000000,0.49676679,-0.86788407,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[233.520,166.370,-5.000],[0.00000000,0.49648590,-0.86804479,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.148,180.397,-5.000],[0.00000000,0.49607848,-0.86827769,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.866,193.636,-5.000],[0.00000000,0.49562088,-0.86853897,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.674,206.088,-5.000],[0.00000000,0.49510320,-0.86883417,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.572,217.753,-5.000],[0.00000000,0.49451277,-0.86917036,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.560,228.630,-5.000],[0.00000000,0.49383309,-0.86955671,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.639,238.720,-5.000],[0.00000000,0.49326403,-0.86987964,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[226.571,239.476,-5.000],[0.00000000,0.49324631,-0.86988969,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,0.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,5.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,6.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[225.851,247.443,15.000],[0.00000000,0.49305950,-0.86999559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_291()
    MoveL [[205.585,249.900,6.000],[0.00000000,0.57716116,-0.81663027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.585,249.900,5.000],[0.00000000,0.57716116,-0.81663027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[205.585,249.900,0.000],[0.00000000,0.57716116,-0.81663027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.784,245.875,-2.625],[0.00000000,0.57289317,-0.81963005,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.792,242.211,-5.000],[0.00000000,0.56910315,-0.82226614,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.351,236.545,-5.000],[0.00000000,0.56321825,-0.82630818,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.799,226.642,-5.000],[0.00000000,0.55292796,-0.83322906,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.130,216.165,-5.000],[0.00000000,0.54361062,-0.83933753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.346,205.112,-5.000],[0.00000000,0.53514421,-0.84476072,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.447,193.481,-5.000],[0.00000000,0.52742442,-0.84960195,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.434,181.269,-5.000],[0.00000000,0.52201091,-0.85293881,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[220.550,180.519,-5.000],[0.00000000,0.52186144,-0.85303027,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,0.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,5.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,6.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[221.771,172.613,15.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_292()
    MoveL [[198.120,249.900,6.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.120,249.900,5.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[198.120,249.900,0.000],[0.00000000,0.57626158,-0.81726531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.900,243.875,-3.926],[0.00000000,0.57244016,-0.81994650,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.356,242.219,-5.000],[0.00000000,0.57077380,-0.82110734,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.415,234.736,-5.000],[0.00000000,0.56321536,-0.82631015,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.820,225.006,-5.000],[0.00000000,0.55292583,-0.83323047,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.117,214.684,-5.000],[0.00000000,0.54360904,-0.83933855,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.304,203.772,-5.000],[0.00000000,0.53514302,-0.84476148,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.381,192.269,-5.000],[0.00000000,0.52742352,-0.84960251,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.350,180.175,-5.000],[0.00000000,0.52201052,-0.85293905,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.857,176.896,-5.000],[0.00000000,0.52150484,-0.85324832,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,0.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,5.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,6.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.078,168.989,15.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_293()
    MoveL [[190.656,249.900,6.000],[0.00000000,0.57580967,-0.81758377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.656,249.900,5.000],[0.00000000,0.57580967,-0.81758377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.656,249.900,0.000],[0.00000000,0.57580967,-0.81758377,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.913,242.225,-5.000],[0.00000000,0.57236895,-0.81999621,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[193.016,241.875,-5.000],[0.00000000,0.57221176,-0.82010591,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[195.478,232.927,-5.000],[0.00000000,0.56321236,-0.82631219,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.841,223.369,-5.000],[0.00000000,0.55292364,-0.83323193,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.103,213.204,-5.000],[0.00000000,0.54360742,-0.83933961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.262,202.432,-5.000],[0.00000000,0.53514180,-0.84476225,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.316,191.058,-5.000],[0.00000000,0.52742260,-0.84960309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.266,179.081,-5.000],[0.00000000,0.52201012,-0.85293929,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[206.382,178.331,-5.000],[0.00000000,0.52186072,-0.85303071,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,0.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,5.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,6.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[207.603,170.424,15.000],[0.00000000,0.52028497,-0.85399271,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_294()
    MoveL [[118.200,119.393,6.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.200,119.393,5.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[118.200,119.393,0.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[116.920,111.496,-5.000],[0.00000000,0.37872198,-0.92551049,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[116.799,110.747,-5.000],[0.00000000,0.37856243,-0.92557576,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[114.995,100.148,-5.000],[0.00000000,0.37269129,-0.92795539,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.126,90.214,-5.000],[0.00000000,0.36408581,-0.93136541,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.193,80.946,-5.000],[0.00000000,0.35428686,-0.93513679,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.198,72.348,-5.000],[0.00000000,0.34304002,-0.93932079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.144,64.423,-5.000],[0.00000000,0.33001766,-0.94397476,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.034,57.177,-5.000],[0.00000000,0.31479288,-0.94916039,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.875,50.617,-5.000],[0.00000000,0.29680315,-0.95493868,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.674,44.749,-5.000],[0.00000000,0.28141671,-0.95958566,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[100.391,44.045,-5.000],[0.00000000,0.28093078,-0.95972803,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,0.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,5.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,6.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[97.407,36.622,15.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_295()
    MoveL [[125.685,120.773,6.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.685,120.773,5.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[125.685,120.773,0.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.406,112.876,-5.000],[0.00000000,0.37910176,-0.92535499,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.875,109.600,-5.000],[0.00000000,0.37856183,-0.92557600,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.051,98.886,-5.000],[0.00000000,0.37268984,-0.92795597,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.158,88.822,-5.000],[0.00000000,0.36408370,-0.93136623,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.194,79.407,-5.000],[0.00000000,0.35428374,-0.93513797,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.160,70.641,-5.000],[0.00000000,0.34303531,-0.93932251,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.056,62.526,-5.000],[0.00000000,0.33001034,-0.94397732,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.883,55.059,-5.000],[0.00000000,0.31478116,-0.94916427,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.639,48.242,-5.000],[0.00000000,0.29678382,-0.95494469,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.325,42.075,-5.000],[0.00000000,0.28140459,-0.95958921,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.087,38.996,-5.000],[0.00000000,0.27976375,-0.96006887,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.103,31.574,0.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[103.103,31.574,5.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.103,31.574,6.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[103.103,31.574,15.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_296()
    MoveL [[132.352,117.100,6.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.352,117.100,5.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.352,117.100,0.000],[0.00000000,0.38040294,-0.92482085,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.072,109.203,-5.000],[0.00000000,0.37872089,-0.92551093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.951,108.453,-5.000],[0.00000000,0.37856125,-0.92557624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[129.108,97.624,-5.000],[0.00000000,0.37268841,-0.92795654,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.189,87.429,-5.000],[0.00000000,0.36408165,-0.93136703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.195,77.867,-5.000],[0.00000000,0.35428073,-0.93513911,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.122,68.935,-5.000],[0.00000000,0.34303079,-0.93932416,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.969,60.628,-5.000],[0.00000000,0.33000340,-0.94397974,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.731,52.941,-5.000],[0.00000000,0.31477023,-0.94916790,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.403,45.868,-5.000],[0.00000000,0.29676613,-0.95495019,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.976,39.401,-5.000],[0.00000000,0.28139359,-0.95959244,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[113.693,38.697,-5.000],[0.00000000,0.28090966,-0.95973421,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[110.709,31.274,0.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[110.709,31.274,5.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.709,31.274,6.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[110.709,31.274,15.000],[0.00000000,0.27580454,-0.96121374,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_297()
    MoveL [[46.306,97.946,6.000],[0.00000000,0.23968108,-0.97085168,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.306,97.946,5.000],[0.00000000,0.23968108,-0.97085168,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.306,97.946,0.000],[0.00000000,0.23968108,-0.97085168,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.391,99.107,-5.000],[0.00000000,0.23600146,-0.97175270,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[37.640,99.217,-5.000],[0.00000000,0.23565218,-0.97183746,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[30.441,100.395,-5.000],[0.00000000,0.22267227,-0.97489336,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.813,101.732,-5.000],[0.00000000,0.20337532,-0.97910085,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.760,103.221,-5.000],[0.00000000,0.18417610,-0.98289326,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.953,104.020,-5.000],[0.00000000,0.16882501,-0.98564604,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.291,104.854,-5.000],[0.00000000,0.15530041,-0.98786729,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.777,105.721,-5.000],[0.00000000,0.14064943,-0.99005946,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.412,106.619,-5.000],[0.00000000,0.12475837,-0.99218715,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[7.351,106.644,-5.000],[0.00000000,0.12428424,-0.99224666,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[5.195,107.546,-3.540],[0.00000000,0.10750497,-0.99420455,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.128,108.500,-2.117],[0.00000000,0.09051913,-0.99589472,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,0.000],[0.00000000,0.08251490,-0.99658983,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,5.000],[0.00000000,0.08251490,-0.99658983,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,6.000],[0.00000000,0.08251490,-0.99658983,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,15.000],[0.00000000,0.08251490,-0.99658983,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_298()
    MoveL [[47.798,90.483,6.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.798,90.483,5.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.798,90.483,0.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.883,91.643,-5.000],[0.00000000,0.92468386,-0.38073582,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.600,92.125,-5.000],[0.00000000,0.92421964,-0.38186130,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.158,93.343,-5.000],[0.00000000,0.91904272,-0.39415794,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.253,94.735,-5.000],[0.00000000,0.91107662,-0.41223706,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.884,96.302,-5.000],[0.00000000,0.90283646,-0.42998410,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.902,97.151,-5.000],[0.00000000,0.89602361,-0.44400642,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.053,98.044,-5.000],[0.00000000,0.88985319,-0.45624697,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.464,98.937,-5.000],[0.00000000,0.88331667,-0.46877677,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[7.338,98.980,-4.917],[0.00000000,0.88299564,-0.46938119,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[4.758,99.960,-3.192],[0.00000000,0.87535528,-0.48348022,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[3.445,100.509,-2.302],[0.00000000,0.87129392,-0.49076155,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[2.312,100.983,-1.535],[0.00000000,0.86468800,-0.50230933,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[1.206,101.517,-0.767],[0.00000000,0.85792903,-0.51376821,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[0.100,102.050,0.000],[0.00000000,0.85792903,-0.51376821,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,102.050,5.000],[0.00000000,0.85792903,-0.51376821,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,102.050,6.000],[0.00000000,0.85792903,-0.51376821,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,102.050,15.000],[0.00000000,0.85792903,-0.51376821,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_299()
    MoveL [[44.226,83.762,6.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.226,83.762,5.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.226,83.762,0.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.311,84.922,-5.000],[0.00000000,0.92435542,-0.38153252,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[35.560,85.033,-5.000],[0.00000000,0.92421792,-0.38186547,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.875,86.291,-5.000],[0.00000000,0.91903833,-0.39416817,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.693,87.739,-5.000],[0.00000000,0.91106984,-0.41225203,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.008,89.384,-5.000],[0.00000000,0.90283081,-0.42999596,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.850,90.283,-5.000],[0.00000000,0.89602032,-0.44401304,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.814,91.234,-5.000],[0.00000000,0.88984906,-0.45625504,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[7.566,91.320,-5.000],[0.00000000,0.88927281,-0.45737716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_13, tBrush \WObj:=wCanvas;
    MoveL [[4.899,92.239,-3.237],[0.00000000,0.88299042,-0.46939101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.104,93.301,-1.368],[0.00000000,0.87320896,-0.48734599,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,94.181,0.000],[0.00000000,0.86692608,-0.49843672,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,94.181,5.000],[0.00000000,0.86692608,-0.49843672,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,94.181,6.000],[0.00000000,0.86692608,-0.49843672,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,94.181,15.000],[0.00000000,0.86692608,-0.49843672,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_300()
    MoveL [[0.100,77.754,6.000],[0.00000000,0.64543574,-0.76381458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,77.754,5.000],[0.00000000,0.64543574,-0.76381458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,77.754,0.000],[0.00000000,0.64543574,-0.76381458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.956,82.496,-4.242],[0.00000000,0.64296449,-0.76589599,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[5.835,83.332,-5.000],[0.00000000,0.64250831,-0.76627871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[11.927,89.129,-5.000],[0.00000000,0.63934103,-0.76892330,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.539,95.346,-5.000],[0.00000000,0.63690063,-0.77094590,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.791,101.146,-5.000],[0.00000000,0.63413347,-0.77322360,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.683,106.529,-5.000],[0.00000000,0.63096958,-0.77580757,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.213,111.493,-5.000],[0.00000000,0.62833398,-0.77794371,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.780,111.997,-5.000],[0.00000000,0.62825223,-0.77800973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,0.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,5.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,6.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,15.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_301()
    MoveL [[0.100,87.675,6.000],[0.00000000,0.64324208,-0.76566287,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,87.675,5.000],[0.00000000,0.64324208,-0.76566287,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,87.675,0.000],[0.00000000,0.64324208,-0.76566287,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[5.856,93.231,-5.000],[0.00000000,0.64114009,-0.76742386,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[7.001,94.336,-5.000],[0.00000000,0.64072146,-0.76777341,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[13.646,100.584,-5.000],[0.00000000,0.63690041,-0.77094609,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.936,106.419,-5.000],[0.00000000,0.63413315,-0.77322387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.871,111.841,-5.000],[0.00000000,0.63096909,-0.77580797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.450,116.850,-5.000],[0.00000000,0.62833368,-0.77794394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.930,119.055,-5.000],[0.00000000,0.62805715,-0.77816721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,0.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,5.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,6.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,15.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_302()
    MoveL [[0.100,97.570,6.000],[0.00000000,0.64991980,-0.76000280,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,97.570,5.000],[0.00000000,0.64991980,-0.76000280,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,97.570,0.000],[0.00000000,0.64991980,-0.76000280,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.074,99.544,-1.745],[0.00000000,0.64407569,-0.76496177,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.869,103.111,-5.000],[0.00000000,0.64000554,-0.76837030,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.753,105.823,-5.000],[0.00000000,0.63690019,-0.77094627,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.080,111.693,-5.000],[0.00000000,0.63413283,-0.77322413,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.058,117.154,-5.000],[0.00000000,0.63096861,-0.77580836,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.687,122.207,-5.000],[0.00000000,0.62833339,-0.77794418,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.255,122.712,-5.000],[0.00000000,0.62825170,-0.77801016,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,0.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,5.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,6.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,15.000],[0.00000000,0.62739014,-0.77870509,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_303()
    MoveL [[17.990,83.425,6.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.990,83.425,5.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.990,83.425,0.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.878,88.191,-2.980],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.802,91.423,-5.000],[0.00000000,0.45043666,-0.89280839,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.784,92.181,-5.000],[0.00000000,0.44727579,-0.89439609,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.987,96.168,-5.000],[0.00000000,0.45179539,-0.89212159,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.190,100.154,-5.000],[0.00000000,0.47120462,-0.88202393,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.390,103.782,-5.000],[0.00000000,0.48975440,-0.87186044,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.590,107.410,-5.000],[0.00000000,0.50763491,-0.86157228,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.788,110.680,-5.000],[0.00000000,0.52468170,-0.85129849,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.985,113.950,-5.000],[0.00000000,0.54119683,-0.84089595,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.180,116.862,-5.000],[0.00000000,0.55690957,-0.83057313,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.375,119.773,-5.000],[0.00000000,0.57219502,-0.82011759,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.539,121.954,-5.000],[0.00000000,0.58479614,-0.81118030,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[19.569,122.355,-4.749],[0.00000000,0.58708537,-0.80952503,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[19.664,123.617,-3.957],[0.00000000,0.60725589,-0.79450631,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.759,124.880,-3.166],[0.00000000,0.62700837,-0.77901252,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.700,126.145,-2.374],[0.00000000,0.63883018,-0.76934777,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.640,127.410,-1.583],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,0.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,5.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,6.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,15.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_304()
    MoveL [[25.216,81.035,6.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.216,81.035,5.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.216,81.035,0.000],[0.00000000,0.46383487,-0.88592167,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.028,89.033,-5.000],[0.00000000,0.46405424,-0.88580679,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.950,92.350,-5.000],[0.00000000,0.46414522,-0.88575912,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.851,96.339,-5.000],[0.00000000,0.48547652,-0.87424971,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.751,100.328,-5.000],[0.00000000,0.50590505,-0.86258917,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.649,103.958,-5.000],[0.00000000,0.52580244,-0.85060672,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.547,107.589,-5.000],[0.00000000,0.54497811,-0.83845028,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.442,110.861,-5.000],[0.00000000,0.56367430,-0.82599715,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.337,114.134,-5.000],[0.00000000,0.58177286,-0.81335130,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.229,117.048,-5.000],[0.00000000,0.59955668,-0.80033230,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.121,119.963,-5.000],[0.00000000,0.61682810,-0.78709790,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[24.042,121.792,-5.000],[0.00000000,0.62882205,-0.77754925,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[23.963,123.622,-5.000],[0.00000000,0.64058626,-0.76788622,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[23.900,125.075,-4.091],[0.00000000,0.64977583,-0.76012589,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,0.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,5.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,6.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,15.000],[0.00000000,0.65050305,-0.75950365,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_305()
    MoveL [[32.322,83.762,6.000],[0.00000000,0.89659204,-0.44285745,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.322,83.762,5.000],[0.00000000,0.89659204,-0.44285745,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.322,83.762,0.000],[0.00000000,0.89659204,-0.44285745,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.211,88.508,-2.967],[0.00000000,0.89659204,-0.44285745,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.134,91.760,-5.000],[0.00000000,0.90337986,-0.42884126,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.116,92.519,-5.000],[0.00000000,0.90493236,-0.42555542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[31.714,96.510,-5.000],[0.00000000,0.90302802,-0.42958165,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.312,100.501,-5.000],[0.00000000,0.89412129,-0.44782487,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.908,104.134,-5.000],[0.00000000,0.88526290,-0.46509095,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.503,107.768,-5.000],[0.00000000,0.87632298,-0.48172402,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.095,111.043,-5.000],[0.00000000,0.86762894,-0.49721225,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.688,114.318,-5.000],[0.00000000,0.85885851,-0.51221291,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.277,117.235,-5.000],[0.00000000,0.85049447,-0.52598399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.867,120.152,-5.000],[0.00000000,0.84206126,-0.53938190,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.509,122.373,-5.000],[0.00000000,0.83488510,-0.55042426,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[28.444,122.770,-4.749],[0.00000000,0.83359596,-0.55237466,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[28.243,124.020,-3.957],[0.00000000,0.82016294,-0.57213001,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[28.041,125.270,-3.166],[0.00000000,0.80628702,-0.59152451,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[27.981,126.535,-2.374],[0.00000000,0.79784714,-0.60285981,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[27.922,127.800,-1.583],[0.00000000,0.78924791,-0.61407470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,0.000],[0.00000000,0.78924791,-0.61407470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,5.000],[0.00000000,0.78924791,-0.61407470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,6.000],[0.00000000,0.78924791,-0.61407470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,15.000],[0.00000000,0.78924791,-0.61407470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_306()
    MoveL [[18.920,143.888,6.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.920,143.888,5.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.920,143.888,0.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.248,136.065,-5.000],[0.00000000,0.84072491,-0.54146249,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.090,135.323,-5.000],[0.00000000,0.84091007,-0.54117488,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[15.939,129.485,-5.000],[0.00000000,0.84653482,-0.53233335,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.821,122.917,-5.000],[0.00000000,0.85270033,-0.52240037,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.732,115.605,-5.000],[0.00000000,0.85753971,-0.51441777,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.668,107.540,-5.000],[0.00000000,0.86143598,-0.50786618,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.627,98.717,-5.000],[0.00000000,0.86463847,-0.50239458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.609,89.131,-5.000],[0.00000000,0.86731625,-0.49775750,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.612,78.781,-5.000],[0.00000000,0.86908287,-0.49466652,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[9.542,78.025,-5.000],[0.00000000,0.86912995,-0.49458380,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,0.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,5.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,6.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,15.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_307()
    MoveL [[26.465,144.894,6.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.465,144.894,5.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.465,144.894,0.000],[0.00000000,0.83876722,-0.54449017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.793,137.070,-5.000],[0.00000000,0.84028655,-0.54214252,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.100,133.825,-5.000],[0.00000000,0.84091482,-0.54116751,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.990,128.196,-5.000],[0.00000000,0.84654174,-0.53232236,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.901,121.792,-5.000],[0.00000000,0.85270368,-0.52239491,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.831,114.611,-5.000],[0.00000000,0.85754146,-0.51441486,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.781,106.653,-5.000],[0.00000000,0.86143694,-0.50786454,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.751,97.920,-5.000],[0.00000000,0.86463904,-0.50239361,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.740,88.411,-5.000],[0.00000000,0.86731659,-0.49775690,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.750,78.125,-5.000],[0.00000000,0.86908300,-0.49466628,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.446,74.821,-5.000],[0.00000000,0.86924221,-0.49438646,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,0.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,5.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,6.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,15.000],[0.00000000,0.86962568,-0.49371163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_308()
    MoveL [[32.940,140.893,6.000],[0.00000000,0.35724915,-0.93400912,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.940,140.893,5.000],[0.00000000,0.35724915,-0.93400912,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.940,140.893,0.000],[0.00000000,0.35724915,-0.93400912,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.269,133.070,-5.000],[0.00000000,0.36062987,-0.93270901,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[31.110,132.327,-5.000],[0.00000000,0.36095036,-0.93258503,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[30.042,126.908,-5.000],[0.00000000,0.37071106,-0.92874825,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.980,120.666,-5.000],[0.00000000,0.38153074,-0.92435615,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.930,113.616,-5.000],[0.00000000,0.39013714,-0.92075676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.894,105.767,-5.000],[0.00000000,0.39714153,-0.91775738,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.875,97.123,-5.000],[0.00000000,0.40295056,-0.91522175,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.872,87.690,-5.000],[0.00000000,0.40784472,-0.91305130,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.888,77.469,-5.000],[0.00000000,0.41109201,-0.91159386,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[23.819,76.713,-5.000],[0.00000000,0.41117873,-0.91155474,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,0.000],[0.00000000,0.41209255,-0.91114199,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,5.000],[0.00000000,0.41209255,-0.91114199,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,6.000],[0.00000000,0.41209255,-0.91114199,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,15.000],[0.00000000,0.41209255,-0.91114199,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_309()
    MoveL [[0.100,60.521,6.000],[0.00000000,0.28297663,-0.95912680,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,60.521,5.000],[0.00000000,0.28297663,-0.95912680,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,60.521,0.000],[0.00000000,0.28297663,-0.95912680,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.191,60.516,-0.057],[0.00000000,0.28973186,-0.95710786,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[8.097,60.297,-5.000],[0.00000000,0.29495407,-0.95551143,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[9.503,60.258,-5.000],[0.00000000,0.29588200,-0.95522450,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[18.209,59.995,-5.000],[0.00000000,0.29461123,-0.95561719,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.308,59.727,-5.000],[0.00000000,0.29313996,-0.95606954,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.801,59.455,-5.000],[0.00000000,0.29141661,-0.95659624,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.690,59.178,-5.000],[0.00000000,0.28937023,-0.95721725,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.976,58.895,-5.000],[0.00000000,0.28690045,-0.95796040,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.661,58.608,-5.000],[0.00000000,0.28475101,-0.95860151,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.419,58.567,-5.000],[0.00000000,0.28468223,-0.95862194,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,0.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,5.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,6.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,15.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_310()
    MoveL [[0.100,53.350,6.000],[0.00000000,0.29632895,-0.95508594,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.350,5.000],[0.00000000,0.29632895,-0.95508594,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.350,0.000],[0.00000000,0.29632895,-0.95508594,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.097,53.126,-5.000],[0.00000000,0.29587780,-0.95522580,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[9.296,53.092,-5.000],[0.00000000,0.29581015,-0.95524675,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[17.983,52.830,-5.000],[0.00000000,0.29461129,-0.95561718,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.060,52.563,-5.000],[0.00000000,0.29314006,-0.95606951,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.528,52.292,-5.000],[0.00000000,0.29141677,-0.95659619,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.386,52.016,-5.000],[0.00000000,0.28937050,-0.95721717,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.635,51.735,-5.000],[0.00000000,0.28690095,-0.95796025,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.275,51.450,-5.000],[0.00000000,0.28475133,-0.95860142,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.588,51.271,-5.000],[0.00000000,0.28451853,-0.95867054,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,0.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,5.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,6.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,15.000],[0.00000000,0.28395723,-0.95883695,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_311()
    MoveL [[0.100,46.179,6.000],[0.00000000,0.32295573,0.94641407,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,46.179,5.000],[0.00000000,0.32295573,0.94641407,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,46.179,0.000],[0.00000000,0.32295573,0.94641407,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.097,45.955,-5.000],[0.00000000,0.32341154,0.94625841,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.089,45.927,-5.000],[0.00000000,0.32346808,0.94623908,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.757,45.666,-5.000],[0.00000000,0.32465348,0.94583303,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.812,45.399,-5.000],[0.00000000,0.32610889,0.94533221,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.254,45.129,-5.000],[0.00000000,0.32781177,0.94474306,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.082,44.854,-5.000],[0.00000000,0.32983115,0.94403994,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.294,44.575,-5.000],[0.00000000,0.33226444,0.94318627,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.889,44.292,-5.000],[0.00000000,0.33437954,0.94243850,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[52.647,44.251,-5.000],[0.00000000,0.33444721,0.94241449,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,0.000],[0.00000000,0.33516036,0.94216110,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,5.000],[0.00000000,0.33516036,0.94216110,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,6.000],[0.00000000,0.33516036,0.94216110,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,15.000],[0.00000000,0.33516036,0.94216110,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_312()
    MoveL [[56.889,28.774,6.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.889,28.774,5.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.889,28.774,0.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.303,25.768,-5.000],[0.00000000,0.87642146,-0.48154483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[65.006,25.482,-5.000],[0.00000000,0.87665368,-0.48112194,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[76.419,21.147,-5.000],[0.00000000,0.88422113,-0.46706852,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.512,17.119,-5.000],[0.00000000,0.89332680,-0.44940765,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.288,13.397,-5.000],[0.00000000,0.90132660,-0.43314011,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.746,9.975,-5.000],[0.00000000,0.90675323,-0.42166170,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[115.485,9.800,-5.000],[0.00000000,0.90690096,-0.42134386,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[123.269,7.955,0.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.269,7.955,5.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.269,7.955,6.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.269,7.955,15.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_313()
    MoveL [[57.212,36.379,6.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.212,36.379,5.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.212,36.379,0.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.625,33.372,-5.000],[0.00000000,0.87586827,-0.48255029,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.700,32.125,-5.000],[0.00000000,0.87665524,-0.48111909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.821,27.900,-5.000],[0.00000000,0.88422384,-0.46706339,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.645,23.963,-5.000],[0.00000000,0.89332885,-0.44940357,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.171,20.313,-5.000],[0.00000000,0.90132816,-0.43313688,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.400,16.950,-5.000],[0.00000000,0.90675389,-0.42166027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.629,16.185,-5.000],[0.00000000,0.90725309,-0.42058510,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.413,14.339,0.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.413,14.339,5.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.413,14.339,6.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[127.413,14.339,15.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_314()
    MoveL [[62.277,42.060,6.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.277,42.060,5.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[62.277,42.060,0.000],[0.00000000,0.87396135,-0.48599543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[69.691,39.053,-5.000],[0.00000000,0.87642439,-0.48153950,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[70.394,38.768,-5.000],[0.00000000,0.87665689,-0.48111610,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[81.224,34.654,-5.000],[0.00000000,0.88422668,-0.46705800,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.778,30.807,-5.000],[0.00000000,0.89333099,-0.44939931,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.055,27.229,-5.000],[0.00000000,0.90132977,-0.43313352,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.054,23.925,-5.000],[0.00000000,0.90675458,-0.42165878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[118.792,23.750,-5.000],[0.00000000,0.90690220,-0.42134120,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[126.576,21.904,0.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.576,21.904,5.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.576,21.904,6.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.576,21.904,15.000],[0.00000000,0.90845136,-0.41799058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_315()
    MoveL [[115.839,21.640,6.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.839,21.640,5.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.839,21.640,0.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.619,26.382,-3.166],[0.00000000,0.65856396,-0.75252476,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.513,29.177,-5.000],[0.00000000,0.66889715,-0.74335496,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.583,32.522,-5.000],[0.00000000,0.68115505,-0.73213919,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.653,35.867,-5.000],[0.00000000,0.69329976,-0.72064932,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.195,40.358,-5.000],[0.00000000,0.70386268,-0.71033607,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.737,44.848,-5.000],[0.00000000,0.71446886,-0.69966724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.306,49.090,-5.000],[0.00000000,0.72468610,-0.68907914,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.875,53.332,-5.000],[0.00000000,0.73500763,-0.67805884,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.475,57.327,-5.000],[0.00000000,0.74494466,-0.66712626,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.075,61.323,-5.000],[0.00000000,0.75506183,-0.65565360,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.710,65.076,-5.000],[0.00000000,0.76512601,-0.64388057,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.344,68.829,-5.000],[0.00000000,0.76553196,-0.64339787,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.710,69.494,-5.000],[0.00000000,0.76277758,-0.64666094,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[135.317,72.416,-2.916],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,0.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,5.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,6.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,15.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_316()
    MoveL [[119.200,18.797,6.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.200,18.797,5.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.200,18.797,0.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.500,24.925,-4.091],[0.00000000,0.64706085,-0.76243837,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[122.026,26.281,-5.000],[0.00000000,0.65053835,-0.75947341,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[123.543,30.189,-5.000],[0.00000000,0.66054648,-0.75078515,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.060,34.096,-5.000],[0.00000000,0.67054803,-0.74186612,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.856,38.411,-5.000],[0.00000000,0.68086541,-0.73240856,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.653,42.726,-5.000],[0.00000000,0.69125251,-0.72261329,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.465,46.771,-5.000],[0.00000000,0.70122431,-0.71294071,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.278,50.816,-5.000],[0.00000000,0.71133152,-0.70285665,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.106,54.591,-5.000],[0.00000000,0.72103044,-0.69290339,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.935,58.366,-5.000],[0.00000000,0.73094681,-0.68243444,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.780,61.870,-5.000],[0.00000000,0.74209742,-0.67029204,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.625,65.375,-5.000],[0.00000000,0.75351731,-0.65742807,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.224,68.283,-5.000],[0.00000000,0.75263792,-0.65843463,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,0.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,5.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,6.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,15.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_317()
    MoveL [[123.601,18.726,6.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.601,18.726,5.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.601,18.726,0.000],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.491,21.097,-1.583],[0.00000000,0.64919278,-0.76062391,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.381,23.468,-3.166],[0.00000000,0.63516259,-0.77237846,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.442,25.768,-4.749],[0.00000000,0.62898286,-0.77741917,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[126.610,26.133,-5.000],[0.00000000,0.62996200,-0.77662596,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[129.467,32.325,-5.000],[0.00000000,0.64656633,-0.76285777,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.518,36.465,-5.000],[0.00000000,0.65649055,-0.75433425,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.569,40.604,-5.000],[0.00000000,0.66651195,-0.74549434,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.680,48.301,-5.000],[0.00000000,0.68575710,-0.72783048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.795,55.409,-5.000],[0.00000000,0.70445431,-0.70974934,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.850,58.665,-5.000],[0.00000000,0.71387389,-0.70027429,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[144.878,60.293,-5.000],[0.00000000,0.72723751,-0.68638590,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[145.906,61.921,-5.000],[0.00000000,0.74046137,-0.67209892,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[146.272,62.586,-5.000],[0.00000000,0.74245587,-0.66989498,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.762,65.295,-3.068],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,0.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,5.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,6.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,15.000],[0.00000000,0.75051229,-0.66085649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_318()
    MoveL [[239.988,95.919,6.000],[0.00000000,0.97750566,-0.21090917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.988,95.919,5.000],[0.00000000,0.97750566,-0.21090917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.988,95.919,0.000],[0.00000000,0.97750566,-0.21090917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.040,102.877,-5.000],[0.00000000,0.97557727,-0.21965653,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[235.665,103.538,-5.000],[0.00000000,0.97539025,-0.22048552,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[233.388,107.946,-5.000],[0.00000000,0.97032222,-0.24181561,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.110,112.355,-5.000],[0.00000000,0.96492198,-0.26253682,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.656,120.531,-5.000],[0.00000000,0.95791963,-0.28703656,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.302,128.067,-5.000],[0.00000000,0.95123979,-0.30845235,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.048,134.966,-5.000],[0.00000000,0.94509474,-0.32679646,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.894,141.230,-5.000],[0.00000000,0.93972514,-0.34193078,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.553,144.480,-5.000],[0.00000000,0.93606401,-0.35182976,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[211.318,144.807,-4.749],[0.00000000,0.93569420,-0.35281207,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[209.838,146.862,-3.166],[0.00000000,0.93994638,-0.34132213,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.165,148.763,-1.583],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,0.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,5.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,6.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,15.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_319()
    MoveL [[247.485,97.231,6.000],[0.00000000,0.97750566,-0.21090917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.485,97.231,5.000],[0.00000000,0.97750566,-0.21090917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.485,97.231,0.000],[0.00000000,0.97750566,-0.21090917,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.538,104.189,-5.000],[0.00000000,0.97793452,-0.20891165,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.900,107.075,-5.000],[0.00000000,0.97811120,-0.20808285,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.363,111.428,-5.000],[0.00000000,0.97484515,-0.22288322,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.827,115.781,-5.000],[0.00000000,0.97147636,-0.23713640,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.852,123.839,-5.000],[0.00000000,0.96558434,-0.26009015,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.978,131.250,-5.000],[0.00000000,0.96007321,-0.27974886,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.202,138.014,-5.000],[0.00000000,0.95516277,-0.29608120,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.527,144.131,-5.000],[0.00000000,0.95109547,-0.30889708,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.884,148.484,-5.000],[0.00000000,0.94703906,-0.32111838,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[212.950,149.600,-4.091],[0.00000000,0.94599118,-0.32419237,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,0.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,5.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,6.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,15.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_320()
    MoveL [[249.900,107.325,6.000],[0.00000000,0.97498125,-0.22228711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,107.325,5.000],[0.00000000,0.97498125,-0.22228711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,107.325,0.000],[0.00000000,0.97498125,-0.22228711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.017,108.969,-1.166],[0.00000000,0.97498125,-0.22228711,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.135,110.612,-2.332],[0.00000000,0.97943552,-0.20175745,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[247.117,112.176,-3.498],[0.00000000,0.98211673,-0.18827299,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.807,114.190,-5.000],[0.00000000,0.98073466,-0.19534463,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.543,119.207,-5.000],[0.00000000,0.97717306,-0.21244485,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.049,127.148,-5.000],[0.00000000,0.97224277,-0.23397435,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.654,134.434,-5.000],[0.00000000,0.96771944,-0.25202992,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.357,141.063,-5.000],[0.00000000,0.96382230,-0.26654564,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.159,147.032,-5.000],[0.00000000,0.96078616,-0.27729040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.095,150.222,-5.000],[0.00000000,0.95524722,-0.29580865,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.062,152.338,-3.166],[0.00000000,0.95140691,-0.30793651,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,0.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,5.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,6.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,15.000],[0.00000000,0.94797889,-0.31833319,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_321()
    MoveL [[249.900,217.841,6.000],[0.00000000,0.91803666,-0.39649552,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,217.841,5.000],[0.00000000,0.91803666,-0.39649552,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,217.841,0.000],[0.00000000,0.91803666,-0.39649552,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.038,219.318,-5.000],[0.00000000,0.91744472,-0.39786328,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[241.827,219.357,-5.000],[0.00000000,0.91742886,-0.39789986,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[233.038,221.064,-5.000],[0.00000000,0.91585346,-0.40151269,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.915,222.723,-5.000],[0.00000000,0.91374100,-0.40629715,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.462,224.333,-5.000],[0.00000000,0.91122189,-0.41191585,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.681,225.893,-5.000],[0.00000000,0.90816817,-0.41860551,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.578,227.400,-5.000],[0.00000000,0.90439299,-0.42670050,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.161,228.852,-5.000],[0.00000000,0.90102907,-0.43375871,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[198.430,229.057,-5.000],[0.00000000,0.90091997,-0.43398527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[190.727,231.217,0.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.727,231.217,5.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.727,231.217,6.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.727,231.217,15.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_322()
    MoveL [[249.900,210.550,6.000],[0.00000000,0.97542488,0.22033227,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,210.550,5.000],[0.00000000,0.97542488,0.22033227,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,210.550,0.000],[0.00000000,0.97542488,0.22033227,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.037,212.025,-5.000],[0.00000000,0.97572028,0.21902038,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[240.491,212.315,-5.000],[0.00000000,0.97577816,0.21876238,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[231.639,214.034,-5.000],[0.00000000,0.97664980,0.21483753,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.443,215.708,-5.000],[0.00000000,0.97776015,0.20972622,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.903,217.336,-5.000],[0.00000000,0.97903318,0.20370086,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.021,218.919,-5.000],[0.00000000,0.98050495,0.19649440,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.795,220.457,-5.000],[0.00000000,0.98222148,0.18772577,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.225,221.950,-5.000],[0.00000000,0.98365883,0.18004249,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.030,222.846,-5.000],[0.00000000,0.98381143,0.17920680,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,0.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,5.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,6.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,15.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_323()
    MoveL [[249.900,203.264,6.000],[0.00000000,0.97642574,0.21585359,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,203.264,5.000],[0.00000000,0.97642574,0.21585359,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,203.264,0.000],[0.00000000,0.97642574,0.21585359,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[248.719,203.497,-0.753],[0.00000000,0.97582389,0.21855830,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[242.037,204.737,-5.000],[0.00000000,0.97571916,0.21902538,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.155,205.272,-5.000],[0.00000000,0.97567392,0.21922682,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.239,207.003,-5.000],[0.00000000,0.97664996,0.21483681,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.970,208.692,-5.000],[0.00000000,0.97776040,0.20972507,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.345,210.339,-5.000],[0.00000000,0.97903357,0.20369895,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.360,211.946,-5.000],[0.00000000,0.98050562,0.19649106,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.011,213.515,-5.000],[0.00000000,0.98222265,0.18771963,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.289,215.048,-5.000],[0.00000000,0.98365957,0.18003847,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[194.559,215.253,-5.000],[0.00000000,0.98370468,0.17979184,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,0.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,5.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,6.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,15.000],[0.00000000,0.98417639,0.17719153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_324()
    MoveL [[47.057,249.900,6.000],[0.00000000,0.96835512,-0.24957637,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.057,249.900,5.000],[0.00000000,0.96835512,-0.24957637,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[47.057,249.900,0.000],[0.00000000,0.96835512,-0.24957637,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[40.947,249.131,-3.849],[0.00000000,0.96846944,-0.24913237,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.120,248.898,-5.000],[0.00000000,0.96844704,-0.24921944,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.217,245.717,-5.000],[0.00000000,0.96814087,-0.25040617,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[13.464,245.626,-5.000],[0.00000000,0.96810237,-0.25055499,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[5.521,244.669,0.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[5.521,244.669,5.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.521,244.669,6.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.521,244.669,15.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_325()
    MoveL [[95.225,249.900,6.000],[0.00000000,0.97160212,-0.23662062,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.225,249.900,5.000],[0.00000000,0.97160212,-0.23662062,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[95.225,249.900,0.000],[0.00000000,0.97160212,-0.23662062,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[87.317,248.689,-5.000],[0.00000000,0.97141479,-0.23738851,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.622,245.827,-5.000],[0.00000000,0.97096951,-0.23920329,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.906,242.027,-5.000],[0.00000000,0.96946295,-0.24523784,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.075,238.600,-5.000],[0.00000000,0.96814087,-0.25040617,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.781,238.203,-5.000],[0.00000000,0.96801051,-0.25090966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.838,237.246,0.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.838,237.246,5.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.838,237.246,6.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.838,237.246,15.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_326()
    MoveL [[105.030,244.346,6.000],[0.00000000,0.97287108,-0.23134791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.030,244.346,5.000],[0.00000000,0.97287108,-0.23134791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[105.030,244.346,0.000],[0.00000000,0.97287108,-0.23134791,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[97.136,243.049,-5.000],[0.00000000,0.97249072,-0.23294162,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[96.387,242.926,-5.000],[0.00000000,0.97245450,-0.23309278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[69.682,238.738,-5.000],[0.00000000,0.97118862,-0.23831210,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.864,234.923,-5.000],[0.00000000,0.96946295,-0.24523782,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.933,231.483,-5.000],[0.00000000,0.96814088,-0.25040616,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[15.179,231.392,-5.000],[0.00000000,0.96810237,-0.25055498,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[7.237,230.435,0.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.237,230.435,5.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[7.237,230.435,6.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[7.237,230.435,15.000],[0.00000000,0.96769513,-0.25212324,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_327()
    MoveL [[36.519,227.642,6.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.519,227.642,5.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.519,227.642,0.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.895,220.003,-5.000],[0.00000000,0.57990600,-0.81468339,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[39.120,219.278,-5.000],[0.00000000,0.57969908,-0.81483065,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.586,204.301,-5.000],[0.00000000,0.57238423,-0.81998555,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.621,189.472,-5.000],[0.00000000,0.56229874,-0.82693417,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.225,174.792,-5.000],[0.00000000,0.55177282,-0.83399446,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.398,160.262,-5.000],[0.00000000,0.54361664,-0.83933363,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[54.550,159.518,-5.000],[0.00000000,0.54337636,-0.83948921,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[56.153,151.680,0.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[56.153,151.680,5.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.153,151.680,6.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[56.153,151.680,15.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_328()
    MoveL [[28.914,227.958,6.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.914,227.958,5.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.914,227.958,0.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.290,220.319,-5.000],[0.00000000,0.58039920,-0.81433210,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.275,217.150,-5.000],[0.00000000,0.57969931,-0.81483048,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.692,202.335,-5.000],[0.00000000,0.57238471,-0.81998521,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.681,187.675,-5.000],[0.00000000,0.56229926,-0.82693382,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.242,173.172,-5.000],[0.00000000,0.55177337,-0.83399409,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.375,158.825,-5.000],[0.00000000,0.54361693,-0.83933344,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.040,155.574,-5.000],[0.00000000,0.54280368,-0.83985961,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.643,147.736,0.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.643,147.736,5.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.643,147.736,6.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.643,147.736,15.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_329()
    MoveL [[22.829,223.385,6.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.829,223.385,5.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.829,223.385,0.000],[0.00000000,0.58208481,-0.81312808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.205,215.746,-5.000],[0.00000000,0.57990643,-0.81468309,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[25.430,215.022,-5.000],[0.00000000,0.57969954,-0.81483032,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[29.799,200.369,-5.000],[0.00000000,0.57238520,-0.81998487,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.742,185.879,-5.000],[0.00000000,0.56229979,-0.82693346,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.259,171.552,-5.000],[0.00000000,0.55177394,-0.83399371,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.352,157.388,-5.000],[0.00000000,0.54361723,-0.83933325,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[40.504,156.645,-5.000],[0.00000000,0.54337689,-0.83948887,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.108,148.807,0.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.108,148.807,5.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.108,148.807,6.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.108,148.807,15.000],[0.00000000,0.54084093,-0.84112489,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_330()
    MoveL [[38.746,179.853,6.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.746,179.853,5.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.746,179.853,0.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.724,180.445,-5.000],[0.00000000,0.96158675,-0.27450123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.481,180.501,-5.000],[0.00000000,0.96157953,-0.27452652,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[72.227,182.308,-5.000],[0.00000000,0.96133390,-0.27538543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.452,184.091,-5.000],[0.00000000,0.96101436,-0.27649848,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.156,185.848,-5.000],[0.00000000,0.96078053,-0.27730988,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[123.913,185.899,-5.000],[0.00000000,0.96077389,-0.27733288,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[131.895,186.436,0.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.895,186.436,5.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.895,186.436,6.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.895,186.436,15.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_331()
    MoveL [[35.663,186.812,6.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.663,186.812,5.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.663,186.812,0.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.641,187.404,-5.000],[0.00000000,0.96160395,-0.27444096,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.950,187.650,-5.000],[0.00000000,0.96157953,-0.27452651,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.714,189.458,-5.000],[0.00000000,0.96133390,-0.27538543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.955,191.242,-5.000],[0.00000000,0.96101436,-0.27649847,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.675,193.000,-5.000],[0.00000000,0.96078053,-0.27730987,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.986,193.223,-5.000],[0.00000000,0.96075807,-0.27738770,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.968,193.760,0.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[133.968,193.760,5.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.968,193.760,6.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[133.968,193.760,15.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_332()
    MoveL [[37.684,194.150,6.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.684,194.150,5.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.684,194.150,0.000],[0.00000000,0.96166280,-0.27423468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.662,194.742,-5.000],[0.00000000,0.96158675,-0.27450123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[46.419,194.799,-5.000],[0.00000000,0.96157953,-0.27452651,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[71.200,196.608,-5.000],[0.00000000,0.96133390,-0.27538543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.458,198.393,-5.000],[0.00000000,0.96101436,-0.27649847,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.194,200.152,-5.000],[0.00000000,0.96078053,-0.27730987,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[122.951,200.203,-5.000],[0.00000000,0.96077389,-0.27733288,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[130.933,200.740,0.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.933,200.740,5.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.933,200.740,6.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.933,200.740,15.000],[0.00000000,0.96070388,-0.27757532,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_333()
    MoveL [[152.076,179.708,6.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.076,179.708,5.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[152.076,179.708,0.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.092,181.455,-2.737],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.413,182.899,-5.000],[0.00000000,0.99539007,-0.09590933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[160.109,183.201,-5.000],[0.00000000,0.99566122,-0.09305232,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[162.055,184.206,-5.000],[0.00000000,0.99719168,-0.07489162,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.000,185.210,-5.000],[0.00000000,0.99838318,-0.05684218,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.728,186.618,-5.000],[0.00000000,0.99918285,-0.04041813,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.457,188.026,-5.000],[0.00000000,0.99970688,-0.02421077,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.617,189.205,-5.000],[0.00000000,0.99995143,-0.00985622,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.778,190.385,-5.000],[0.00000000,0.99999050,0.00435950,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.939,191.564,-5.000],[0.00000000,0.99982990,0.01844393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.100,192.744,-5.000],[0.00000000,0.99947485,0.03240394,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.084,193.897,-5.000],[0.00000000,0.99890781,0.04672459,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.069,195.050,-5.000],[0.00000000,0.99814192,0.06093206,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.053,196.203,-5.000],[0.00000000,0.99718118,0.07503131,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.037,197.356,-5.000],[0.00000000,0.99602922,0.08902690,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.844,198.482,-5.000],[0.00000000,0.99462805,0.10351349,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.651,199.608,-5.000],[0.00000000,0.99302517,0.11790259,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.459,200.734,-5.000],[0.00000000,0.99122341,0.13219741,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.266,201.860,-5.000],[0.00000000,0.98922534,0.14640091,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.308,203.237,-5.000],[0.00000000,0.98662297,0.16301877,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.350,204.615,-5.000],[0.00000000,0.98375639,0.17950867,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[197.684,204.840,-4.749],[0.00000000,0.98326347,0.18218934,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[199.783,206.256,-3.166],[0.00000000,0.98365049,0.18008809,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.964,207.544,-1.583],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.144,208.832,0.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[204.144,208.832,5.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.144,208.832,6.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[204.144,208.832,15.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_334()
    MoveL [[146.871,185.261,6.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.871,185.261,5.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.871,185.261,0.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.207,188.452,-5.000],[0.00000000,0.99415168,-0.10799273,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[157.250,189.775,-5.000],[0.00000000,0.99422059,-0.10735647,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.620,190.830,-5.000],[0.00000000,0.99559613,-0.09374621,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.990,191.886,-5.000],[0.00000000,0.99676979,-0.08031176,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.361,192.941,-5.000],[0.00000000,0.99775022,-0.06704095,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.731,193.997,-5.000],[0.00000000,0.99854510,-0.05392285,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.927,195.026,-5.000],[0.00000000,0.99919540,-0.04010684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.122,196.055,-5.000],[0.00000000,0.99965083,-0.02642399,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.318,197.084,-5.000],[0.00000000,0.99991722,-0.01286660,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[175.514,198.113,-5.000],[0.00000000,0.99999984,0.00057233,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.535,199.115,-5.000],[0.00000000,0.99989770,0.01430326,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.556,200.118,-5.000],[0.00000000,0.99960994,0.02792777,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.577,201.120,-5.000],[0.00000000,0.99914054,0.04145101,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.599,202.123,-5.000],[0.00000000,0.99849308,0.05487777,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.445,203.099,-5.000],[0.00000000,0.99763644,0.06871348,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.292,204.075,-5.000],[0.00000000,0.99659436,0.08246015,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.139,205.051,-5.000],[0.00000000,0.99536963,0.09612130,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.986,206.027,-5.000],[0.00000000,0.99396472,0.10970017,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.698,207.567,-5.000],[0.00000000,0.99142346,0.13068863,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.410,209.107,-5.000],[0.00000000,0.98845946,0.15148561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[197.675,209.825,-4.091],[0.00000000,0.98693409,0.16112451,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[203.310,213.154,0.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[203.310,213.154,5.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.310,213.154,6.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[203.310,213.154,15.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_335()
    MoveL [[146.359,192.856,6.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.359,192.856,5.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.359,192.856,0.000],[0.00000000,0.99398388,-0.10952650,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[153.695,196.046,-5.000],[0.00000000,0.99266426,-0.12090357,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.391,196.349,-5.000],[0.00000000,0.99253229,-0.12198215,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[159.198,198.158,-5.000],[0.00000000,0.99469939,-0.10282568,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.005,199.968,-5.000],[0.00000000,0.99643665,-0.08434456,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.236,200.846,-5.000],[0.00000000,0.99746800,-0.07111675,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.466,201.724,-5.000],[0.00000000,0.99831559,-0.05801705,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[172.927,203.481,-5.000],[0.00000000,0.99948237,-0.03217143,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.044,205.185,-5.000],[0.00000000,0.99998130,-0.00611479,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.160,206.890,-5.000],[0.00000000,0.99980867,0.01956096,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.933,208.542,-5.000],[0.00000000,0.99895568,0.04568961,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.706,210.194,-5.000],[0.00000000,0.99744012,0.07150672,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.806,211.173,-5.000],[0.00000000,0.99624806,0.08654367,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.907,212.153,-5.000],[0.00000000,0.99483740,0.10148172,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[193.271,212.323,-4.749],[0.00000000,0.99457059,0.10406412,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[194.419,212.859,-3.957],[0.00000000,0.99243796,0.12274731,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[195.567,213.394,-3.166],[0.00000000,0.98995712,0.14136796,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[197.747,214.682,-1.583],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.928,215.970,0.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[199.928,215.970,5.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.928,215.970,6.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[199.928,215.970,15.000],[0.00000000,0.98623426,0.16535409,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_336()
    MoveL [[182.916,212.594,6.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.916,212.594,5.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.916,212.594,0.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.137,206.995,-3.502],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.232,204.600,-5.000],[0.00000000,0.90636639,-0.42249256,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.262,203.841,-5.000],[0.00000000,0.90830580,-0.41830680,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.629,200.706,-5.000],[0.00000000,0.90806090,-0.41883816,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.995,197.571,-5.000],[0.00000000,0.89840118,-0.43917574,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.355,194.101,-5.000],[0.00000000,0.88862118,-0.45864190,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.714,190.632,-5.000],[0.00000000,0.87860659,-0.47754629,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.067,186.829,-5.000],[0.00000000,0.86860810,-0.49549971,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.420,183.027,-5.000],[0.00000000,0.85839855,-0.51298336,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.766,178.892,-5.000],[0.00000000,0.84818110,-0.52970635,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.112,174.758,-5.000],[0.00000000,0.83776625,-0.54602903,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.451,170.293,-5.000],[0.00000000,0.82732107,-0.56172934,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.791,165.827,-5.000],[0.00000000,0.81668529,-0.57708330,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.252,159.164,-5.000],[0.00000000,0.80213810,-0.59713857,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[187.280,158.762,-4.749],[0.00000000,0.80125130,-0.59832797,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[187.455,156.236,-3.166],[0.00000000,0.78780350,-0.61592665,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.494,153.703,-1.583],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,0.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,5.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,6.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,15.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_337()
    MoveL [[189.977,215.434,6.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.977,215.434,5.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.977,215.434,0.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.294,207.441,-5.000],[0.00000000,0.89987112,-0.43615590,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.425,204.125,-5.000],[0.00000000,0.89977046,-0.43636352,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.540,200.960,-5.000],[0.00000000,0.89048163,-0.45501920,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.656,197.795,-5.000],[0.00000000,0.88104769,-0.47302746,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.764,194.302,-5.000],[0.00000000,0.87138677,-0.49059668,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.872,190.808,-5.000],[0.00000000,0.86157445,-0.50763123,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.974,186.987,-5.000],[0.00000000,0.85171703,-0.52400200,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.075,183.166,-5.000],[0.00000000,0.84171251,-0.53992597,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.170,179.016,-5.000],[0.00000000,0.83164633,-0.55530566,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.264,174.867,-5.000],[0.00000000,0.82143322,-0.57030471,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.352,170.389,-5.000],[0.00000000,0.81114266,-0.58484835,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.439,165.911,-5.000],[0.00000000,0.80070218,-0.59906262,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.507,161.833,-5.000],[0.00000000,0.79184874,-0.61071726,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.576,157.755,-5.000],[0.00000000,0.78288665,-0.62216436,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[191.600,156.300,-4.091],[0.00000000,0.77966343,-0.62619880,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,0.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,5.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,6.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,15.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_338()
    MoveL [[197.241,213.161,6.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.241,213.161,5.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.241,213.161,0.000],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.461,207.604,-3.476],[0.00000000,0.90011360,-0.43565527,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.558,205.167,-5.000],[0.00000000,0.89319230,-0.44967491,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.588,204.409,-5.000],[0.00000000,0.89099373,-0.45401560,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.520,202.811,-5.000],[0.00000000,0.88163950,-0.47192350,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[197.452,201.214,-5.000],[0.00000000,0.87199225,-0.48951968,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[197.316,198.019,-5.000],[0.00000000,0.86263214,-0.50583178,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.173,194.502,-5.000],[0.00000000,0.85318297,-0.52161176,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.030,190.985,-5.000],[0.00000000,0.84365553,-0.53688486,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.880,187.145,-5.000],[0.00000000,0.83401222,-0.55174597,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.730,183.305,-5.000],[0.00000000,0.82427906,-0.56618375,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.573,179.140,-5.000],[0.00000000,0.81442264,-0.58027215,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.416,174.975,-5.000],[0.00000000,0.80446507,-0.59399996,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.252,170.485,-5.000],[0.00000000,0.79437661,-0.60742556,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.087,165.996,-5.000],[0.00000000,0.78417551,-0.62053909,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.849,159.297,-5.000],[0.00000000,0.77529600,-0.63159807,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.745,156.364,-3.166],[0.00000000,0.77140921,-0.63633940,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,0.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,5.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,6.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,15.000],[0.00000000,0.77946717,-0.62644308,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_339()
    MoveL [[230.456,93.564,6.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.456,93.564,5.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.456,93.564,0.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.463,93.904,-5.000],[0.00000000,0.94372547,-0.33072987,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.705,93.937,-5.000],[0.00000000,0.94369611,-0.33081361,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.145,94.430,-5.000],[0.00000000,0.94261832,-0.33387228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.155,94.986,-5.000],[0.00000000,0.94103919,-0.33829757,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.736,95.603,-5.000],[0.00000000,0.93924397,-0.34325029,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.890,96.283,-5.000],[0.00000000,0.93718629,-0.34882926,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.618,97.023,-5.000],[0.00000000,0.93480585,-0.35515916,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.924,97.824,-5.000],[0.00000000,0.93280008,-0.36039423,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[166.170,97.908,-5.000],[0.00000000,0.93273757,-0.36055600,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,0.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,5.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,6.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,15.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_340()
    MoveL [[232.708,86.293,6.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.708,86.293,5.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.708,86.293,0.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[224.715,86.634,-5.000],[0.00000000,0.94379535,-0.33053038,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.400,86.775,-5.000],[0.00000000,0.94369606,-0.33081376,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.780,87.271,-5.000],[0.00000000,0.94261819,-0.33387264,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.722,87.831,-5.000],[0.00000000,0.94103901,-0.33829806,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.228,88.453,-5.000],[0.00000000,0.93924371,-0.34325099,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.297,89.139,-5.000],[0.00000000,0.93718591,-0.34883029,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.930,89.888,-5.000],[0.00000000,0.93480527,-0.35516068,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.125,90.700,-5.000],[0.00000000,0.93279973,-0.36039514,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.827,91.070,-5.000],[0.00000000,0.93258821,-0.36094215,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,0.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,5.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,6.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,15.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_341()
    MoveL [[229.846,79.240,6.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.846,79.240,5.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.846,79.240,0.000],[0.00000000,0.94403438,-0.32984706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.853,79.581,-5.000],[0.00000000,0.94372537,-0.33073014,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.095,79.613,-5.000],[0.00000000,0.94369601,-0.33081391,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[210.414,80.112,-5.000],[0.00000000,0.94261807,-0.33387299,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.290,80.675,-5.000],[0.00000000,0.94103884,-0.33829855,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.720,81.303,-5.000],[0.00000000,0.93924346,-0.34325168,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.705,81.995,-5.000],[0.00000000,0.93718554,-0.34883128,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.241,82.753,-5.000],[0.00000000,0.93480471,-0.35516216,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.326,83.576,-5.000],[0.00000000,0.93279939,-0.36039603,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[164.572,83.661,-5.000],[0.00000000,0.93273693,-0.36055764,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,0.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,5.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,6.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,15.000],[0.00000000,0.93207693,-0.36226040,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_342()
    MoveL [[149.689,138.915,6.000],[0.00000000,0.96415171,-0.26535161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.689,138.915,5.000],[0.00000000,0.96415171,-0.26535161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.689,138.915,0.000],[0.00000000,0.96415171,-0.26535161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.852,139.216,-3.653],[0.00000000,0.96432898,-0.26470665,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.700,139.322,-5.000],[0.00000000,0.96450568,-0.26406209,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.990,139.504,-5.000],[0.00000000,0.96480919,-0.26295098,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.530,139.791,-5.000],[0.00000000,0.96536098,-0.26091797,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.471,140.077,-5.000],[0.00000000,0.96581887,-0.25921788,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.812,140.363,-5.000],[0.00000000,0.96620496,-0.25777504,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.554,140.649,-5.000],[0.00000000,0.96653490,-0.25653514,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.695,140.934,-5.000],[0.00000000,0.96682012,-0.25545814,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.390,141.154,-5.000],[0.00000000,0.96696889,-0.25489442,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.236,141.219,-3.653],[0.00000000,0.96701270,-0.25472818,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,0.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,5.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,6.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,15.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_343()
    MoveL [[149.385,133.032,6.000],[0.00000000,0.96415171,-0.26535161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.385,133.032,5.000],[0.00000000,0.96415171,-0.26535161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.385,133.032,0.000],[0.00000000,0.96415171,-0.26535161,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.548,133.334,-3.653],[0.00000000,0.96432903,-0.26470649,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.396,133.439,-5.000],[0.00000000,0.96450664,-0.26405859,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.716,133.619,-5.000],[0.00000000,0.96480926,-0.26295073,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.281,133.905,-5.000],[0.00000000,0.96536101,-0.26091783,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.242,134.191,-5.000],[0.00000000,0.96581889,-0.25921779,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.601,134.476,-5.000],[0.00000000,0.96620498,-0.25777499,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.357,134.761,-5.000],[0.00000000,0.96653491,-0.25653511,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.512,135.046,-5.000],[0.00000000,0.96682012,-0.25545812,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.218,135.266,-5.000],[0.00000000,0.96696884,-0.25489461,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.064,135.331,-3.653],[0.00000000,0.96701270,-0.25472817,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,0.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,5.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,6.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,15.000],[0.00000000,0.96707270,-0.25450028,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_344()
    MoveL [[0.100,17.650,6.000],[0.00000000,0.86672268,-0.49879034,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,17.650,5.000],[0.00000000,0.86672268,-0.49879034,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,17.650,0.000],[0.00000000,0.86672268,-0.49879034,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.573,16.886,-1.037],[0.00000000,0.87046179,-0.49223599,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[4.060,15.505,-2.815],[0.00000000,0.87160073,-0.49021645,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.565,13.938,-4.662],[0.00000000,0.86987016,-0.49328076,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[7.009,13.629,-5.000],[0.00000000,0.86965287,-0.49366374,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[9.086,12.183,-5.000],[0.00000000,0.86854821,-0.49560469,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.618,10.238,-5.000],[0.00000000,0.86767118,-0.49713853,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.158,8.102,-5.000],[0.00000000,0.86725924,-0.49785682,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.636,5.836,-5.000],[0.00000000,0.86731953,-0.49775178,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[16.702,5.775,-4.944],[0.00000000,0.86731951,-0.49775181,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[19.247,3.256,-2.706],[0.00000000,0.86784889,-0.49682825,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.790,0.546,-0.383],[0.00000000,0.87335213,-0.48708937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,0.000],[0.00000000,0.87359446,-0.48665462,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,5.000],[0.00000000,0.87359446,-0.48665462,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,6.000],[0.00000000,0.87359446,-0.48665462,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,15.000],[0.00000000,0.87359446,-0.48665462,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_345()
    MoveL [[0.100,25.450,6.000],[0.00000000,0.83640012,-0.54811937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.450,5.000],[0.00000000,0.83640012,-0.54811937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.450,0.000],[0.00000000,0.83640012,-0.54811937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.314,24.738,-0.879],[0.00000000,0.84381066,-0.53664101,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[2.621,23.983,-1.823],[0.00000000,0.84575540,-0.53357080,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[5.216,22.345,-3.741],[0.00000000,0.84603009,-0.53313515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.864,21.186,-5.000],[0.00000000,0.84529574,-0.53429871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[7.787,20.536,-5.000],[0.00000000,0.84482973,-0.53503526,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[10.332,18.556,-5.000],[0.00000000,0.84400270,-0.53633892,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.852,16.404,-5.000],[0.00000000,0.84359415,-0.53698129,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.347,14.081,-5.000],[0.00000000,0.84363171,-0.53692228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.817,11.586,-5.000],[0.00000000,0.84412866,-0.53614066,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.261,8.920,-5.000],[0.00000000,0.84508679,-0.53462914,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.451,6.352,-5.000],[0.00000000,0.84637024,-0.53259498,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[22.681,6.083,-4.779],[0.00000000,0.84649903,-0.53239026,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[25.075,3.075,-2.376],[0.00000000,0.85252561,-0.52268545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,0.000],[0.00000000,0.85250754,-0.52271493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,5.000],[0.00000000,0.85250754,-0.52271493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,6.000],[0.00000000,0.85250754,-0.52271493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,15.000],[0.00000000,0.85250754,-0.52271493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_346()
    MoveL [[0.100,33.544,6.000],[0.00000000,0.84583507,-0.53344450,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,33.544,5.000],[0.00000000,0.84583507,-0.53344450,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,33.544,0.000],[0.00000000,0.84583507,-0.53344450,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.584,32.201,-1.765],[0.00000000,0.84583507,-0.53344450,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.329,31.798,-2.294],[0.00000000,0.83356995,-0.55241392,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.035,31.330,-2.824],[0.00000000,0.82428515,-0.56617488,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.740,30.862,-3.353],[0.00000000,0.82389038,-0.56674919,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.132,29.883,-4.416],[0.00000000,0.82130126,-0.57049473,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[6.875,29.317,-5.000],[0.00000000,0.82148978,-0.57022323,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[8.860,27.805,-5.000],[0.00000000,0.82185456,-0.56969736,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.514,25.567,-5.000],[0.00000000,0.82090998,-0.57105762,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.099,23.173,-5.000],[0.00000000,0.82041544,-0.57176788,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.618,20.625,-5.000],[0.00000000,0.82041097,-0.57177429,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.076,17.923,-5.000],[0.00000000,0.82091705,-0.57104745,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.475,15.070,-5.000],[0.00000000,0.82193853,-0.56957620,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.820,12.066,-5.000],[0.00000000,0.82346825,-0.56736235,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.114,8.911,-5.000],[0.00000000,0.82549021,-0.56441644,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[26.711,8.031,-5.000],[0.00000000,0.82608781,-0.56354141,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[27.237,7.257,-4.415],[0.00000000,0.82660721,-0.56277928,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[28.360,5.604,-3.166],[0.00000000,0.84031758,-0.54209443,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.579,4.020,-1.917],[0.00000000,0.84828662,-0.52953735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,0.000],[0.00000000,0.84828662,-0.52953735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,5.000],[0.00000000,0.84828662,-0.52953735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,6.000],[0.00000000,0.84828662,-0.52953735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,15.000],[0.00000000,0.84828662,-0.52953735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_347()
    MoveL [[38.783,31.703,6.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.783,31.703,5.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.783,31.703,0.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.472,34.140,-1.583],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.161,36.578,-3.166],[0.00000000,0.69564851,-0.71838231,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[40.402,37.821,-3.957],[0.00000000,0.70840701,-0.70580415,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[40.643,39.064,-4.749],[0.00000000,0.72095492,-0.69298196,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[40.720,39.459,-5.000],[0.00000000,0.72253693,-0.69133233,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[41.387,42.903,-5.000],[0.00000000,0.73625850,-0.67670039,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.055,46.348,-5.000],[0.00000000,0.74984868,-0.66160937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.723,49.792,-5.000],[0.00000000,0.76332155,-0.64601874,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.391,53.237,-5.000],[0.00000000,0.77669127,-0.62988147,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.045,56.409,-5.000],[0.00000000,0.78864013,-0.61485506,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.699,59.580,-5.000],[0.00000000,0.80053059,-0.59929189,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.354,62.752,-5.000],[0.00000000,0.81237460,-0.58313593,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.008,65.924,-5.000],[0.00000000,0.82418504,-0.56632059,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.893,70.213,-5.000],[0.00000000,0.82797254,-0.56076864,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.114,70.939,-5.000],[0.00000000,0.82572624,-0.56407107,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.169,74.403,-2.737],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,0.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,5.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,6.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,15.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_348()
    MoveL [[42.370,29.152,6.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.370,29.152,5.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.370,29.152,0.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.150,35.450,-4.091],[0.00000000,0.67945901,-0.73371347,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[44.553,36.848,-5.000],[0.00000000,0.68549128,-0.72808084,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[45.619,40.546,-5.000],[0.00000000,0.70134401,-0.71282296,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.685,44.245,-5.000],[0.00000000,0.71705727,-0.69701426,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.752,47.944,-5.000],[0.00000000,0.73265246,-0.68060294,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.818,51.642,-5.000],[0.00000000,0.74815152,-0.66352792,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.051,55.763,-5.000],[0.00000000,0.76504461,-0.64397729,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.668,57.823,-5.000],[0.00000000,0.77346796,-0.63383540,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.284,59.884,-5.000],[0.00000000,0.78188157,-0.62342699,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.901,61.944,-5.000],[0.00000000,0.79029006,-0.61273291,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.517,64.004,-5.000],[0.00000000,0.79869839,-0.60173157,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.133,66.065,-5.000],[0.00000000,0.80711193,-0.59039845,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.750,68.125,-5.000],[0.00000000,0.81553657,-0.57870553,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.717,71.299,-5.000],[0.00000000,0.81532965,-0.57899704,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,0.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,5.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,6.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,15.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_349()
    MoveL [[46.761,29.448,6.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.761,29.448,5.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.761,29.448,0.000],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.450,31.885,-1.583],[0.00000000,0.68041056,-0.73283114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.139,34.322,-3.166],[0.00000000,0.66283235,-0.74876784,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.056,36.683,-4.749],[0.00000000,0.65623155,-0.75455957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[49.201,37.058,-5.000],[0.00000000,0.65798401,-0.75303190,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[50.462,40.306,-5.000],[0.00000000,0.67310213,-0.73954954,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.723,43.553,-5.000],[0.00000000,0.68812453,-0.72559261,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.984,46.800,-5.000],[0.00000000,0.70306844,-0.71112219,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.245,50.048,-5.000],[0.00000000,0.71795173,-0.69609289,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.431,53.028,-5.000],[0.00000000,0.73130440,-0.68205123,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.617,56.007,-5.000],[0.00000000,0.74463980,-0.66746653,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.802,58.987,-5.000],[0.00000000,0.75797425,-0.65228447,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.988,61.967,-5.000],[0.00000000,0.77132587,-0.63644041,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.798,64.002,-5.000],[0.00000000,0.78712996,-0.61678718,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.607,66.037,-5.000],[0.00000000,0.80261671,-0.59649511,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[60.828,66.763,-5.000],[0.00000000,0.80475833,-0.59360258,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[61.883,70.226,-2.737],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,0.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,5.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,6.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,15.000],[0.00000000,0.81483034,-0.57969951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_350()
    MoveL [[0.100,101.259,6.000],[0.00000000,0.95215491,-0.30561581,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,101.259,5.000],[0.00000000,0.95215491,-0.30561581,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,101.259,0.000],[0.00000000,0.95215491,-0.30561581,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.681,94.105,-5.000],[0.00000000,0.95557833,-0.29473728,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[3.831,93.805,-5.000],[0.00000000,0.95571894,-0.29428100,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[9.555,83.613,-5.000],[0.00000000,0.95976133,-0.28081701,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.610,81.734,-3.653],[0.00000000,0.96048587,-0.27832876,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,0.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,5.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,6.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,15.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_351()
    MoveL [[0.100,114.245,6.000],[0.00000000,0.95019529,-0.31165510,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,114.245,5.000],[0.00000000,0.95019529,-0.31165510,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,114.245,0.000],[0.00000000,0.95019529,-0.31165510,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.643,109.000,-3.643],[0.00000000,0.95199961,-0.30609924,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.636,107.069,-5.000],[0.00000000,0.95271419,-0.30386784,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.020,96.593,-5.000],[0.00000000,0.95650010,-0.29173200,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.635,86.595,-5.000],[0.00000000,0.95986762,-0.28045347,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.690,84.716,-3.653],[0.00000000,0.96048562,-0.27832960,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,0.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,5.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,6.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,15.000],[0.00000000,0.96180186,-0.27374656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_352()
    MoveL [[34.526,67.208,6.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.526,67.208,5.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.526,67.208,0.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[37.590,65.224,-2.281],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[38.184,64.839,-2.723],[0.00000000,0.98516007,-0.17163812,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[38.778,64.455,-3.166],[0.00000000,0.98749041,-0.15767908,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[39.412,64.139,-3.608],[0.00000000,0.99020912,-0.13959189,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[40.045,63.824,-4.050],[0.00000000,0.99259746,-0.12145075,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[41.313,63.194,-4.935],[0.00000000,0.99468184,-0.10299535,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[41.408,63.152,-5.000],[0.00000000,0.99481234,-0.10172712,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[42.715,62.567,-5.000],[0.00000000,0.99644260,-0.08427422,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[44.023,61.983,-5.000],[0.00000000,0.99776893,-0.06676196,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[45.466,61.401,-5.000],[0.00000000,0.99877951,-0.04939110,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[46.910,60.820,-5.000],[0.00000000,0.99948903,-0.03196356,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[48.443,60.263,-5.000],[0.00000000,0.99988387,-0.01523994,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[49.977,59.706,-5.000],[0.00000000,0.99999882,0.00153602,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[51.600,59.173,-5.000],[0.00000000,0.99984371,0.01767949,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[53.224,58.640,-5.000],[0.00000000,0.99942613,0.03387331,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[54.938,58.132,-5.000],[0.00000000,0.99877400,0.04950241,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[56.652,57.624,-5.000],[0.00000000,0.99787340,0.06518190,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[58.457,57.140,-5.000],[0.00000000,0.99676589,0.08036024,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[60.262,56.656,-5.000],[0.00000000,0.99542071,0.09559080,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[62.158,56.198,-5.000],[0.00000000,0.99374197,0.11170003,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[64.055,55.739,-5.000],[0.00000000,0.99179222,0.12786007,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[66.089,55.318,-5.000],[0.00000000,0.98995418,0.14138851,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.123,54.897,-5.000],[0.00000000,0.98791742,0.15498122,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.157,54.476,-5.000],[0.00000000,0.98567753,0.16864106,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.192,54.054,-5.000],[0.00000000,0.98322975,0.18237120,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.628,53.313,-5.000],[0.00000000,0.97948583,0.20151305,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.065,52.572,-5.000],[0.00000000,0.97525653,0.22107623,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[81.808,52.420,-5.000],[0.00000000,0.97543189,0.22030121,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,0.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,5.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,6.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,15.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_353()
    MoveL [[31.031,64.532,6.000],[0.00000000,0.92567468,-0.37832048,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.031,64.532,5.000],[0.00000000,0.92567468,-0.37832048,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.031,64.532,0.000],[0.00000000,0.92567468,-0.37832048,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.525,60.975,-4.091],[0.00000000,0.92793644,-0.37273846,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[37.765,60.214,-5.000],[0.00000000,0.92807155,-0.37240192,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[39.099,59.395,-5.000],[0.00000000,0.92820509,-0.37206896,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[41.859,57.868,-5.000],[0.00000000,0.93002820,-0.36748815,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.803,56.395,-5.000],[0.00000000,0.93112271,-0.36470604,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.932,54.976,-5.000],[0.00000000,0.93155274,-0.36360624,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.246,53.610,-5.000],[0.00000000,0.93136894,-0.36407677,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.746,52.298,-5.000],[0.00000000,0.93060935,-0.36601399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.430,51.039,-5.000],[0.00000000,0.92930030,-0.36932500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.299,49.834,-5.000],[0.00000000,0.92856398,-0.37117238,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.592,47.585,-5.000],[0.00000000,0.92206336,-0.38703896,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.625,45.550,-5.000],[0.00000000,0.91276734,-0.40847985,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.876,44.884,-5.000],[0.00000000,0.91334625,-0.40718378,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,0.000],[0.00000000,0.91473436,-0.40405575,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,5.000],[0.00000000,0.91473436,-0.40405575,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,6.000],[0.00000000,0.91473436,-0.40405575,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,15.000],[0.00000000,0.91473436,-0.40405575,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_354()
    MoveL [[30.020,60.248,6.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.020,60.248,5.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.020,60.248,0.000],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.916,58.374,-2.156],[0.00000000,0.98263241,-0.18556278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[34.272,57.495,-3.166],[0.00000000,0.98004055,-0.19879768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[35.579,56.545,-4.176],[0.00000000,0.97899305,-0.20389363,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[36.646,55.770,-5.000],[0.00000000,0.98224384,-0.18760875,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[36.886,55.595,-5.000],[0.00000000,0.98293909,-0.18393135,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[38.290,54.674,-5.000],[0.00000000,0.98640501,-0.16433248,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[39.695,53.753,-5.000],[0.00000000,0.98948537,-0.14463297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[41.195,52.862,-5.000],[0.00000000,0.99206201,-0.12574959,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[42.696,51.970,-5.000],[0.00000000,0.99428278,-0.10677902,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[44.292,51.108,-5.000],[0.00000000,0.99607038,-0.08856518,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[45.888,50.246,-5.000],[0.00000000,0.99752775,-0.07027372,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[47.578,49.413,-5.000],[0.00000000,0.99861163,-0.05267648,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[49.269,48.580,-5.000],[0.00000000,0.99938703,-0.03500793,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[51.054,47.776,-5.000],[0.00000000,0.99983851,-0.01797065,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[52.839,46.972,-5.000],[0.00000000,0.99999963,-0.00086553,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[54.718,46.197,-5.000],[0.00000000,0.99987722,0.01567003,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.597,45.422,-5.000],[0.00000000,0.99947911,0.03227241,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.570,44.675,-5.000],[0.00000000,0.99875049,0.04997462,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.543,43.929,-5.000],[0.00000000,0.99770289,0.06774172,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.655,43.226,-5.000],[0.00000000,0.99660564,0.08232370,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.767,42.522,-5.000],[0.00000000,0.99528639,0.09697937,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.880,41.819,-5.000],[0.00000000,0.99374071,0.11171124,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.992,41.115,-5.000],[0.00000000,0.99196379,0.12652212,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[71.481,40.415,-5.000],[0.00000000,0.98977593,0.14263099,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.970,39.714,-5.000],[0.00000000,0.98730420,0.15884083,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.078,39.121,-5.000],[0.00000000,0.98427852,0.17662333,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.185,38.528,-5.000],[0.00000000,0.98091011,0.19446169,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[78.929,38.375,-5.000],[0.00000000,0.98029738,0.19752733,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[82.476,37.648,-2.737],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,0.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,5.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,6.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,15.000],[0.00000000,0.97724278,0.21212390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_355()
    MoveL [[173.634,66.703,6.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.634,66.703,5.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.634,66.703,0.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.067,67.406,-1.583],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.501,68.108,-3.166],[0.00000000,0.96612367,0.25807955,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.686,68.554,-3.957],[0.00000000,0.96128941,0.27554070,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[180.870,69.001,-4.749],[0.00000000,0.95613090,0.29293974,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[181.247,69.143,-5.000],[0.00000000,0.95559292,0.29468997,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[185.709,70.825,-5.000],[0.00000000,0.94888247,0.31562963,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.628,72.126,-5.000],[0.00000000,0.94361612,0.33104172,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.547,73.427,-5.000],[0.00000000,0.93792758,0.34683117,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.778,74.668,-5.000],[0.00000000,0.93133070,0.36417458,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.009,75.910,-5.000],[0.00000000,0.92413491,0.38206630,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.852,77.171,-5.000],[0.00000000,0.91525464,0.40287583,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.091,78.274,-5.000],[0.00000000,0.91344387,0.40696473,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.840,78.397,-5.000],[0.00000000,0.91506308,0.40331075,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.413,78.982,-2.737],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,0.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,5.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,6.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,15.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_356()
    MoveL [[173.361,62.310,6.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.361,62.310,5.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.361,62.310,0.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.650,64.125,-4.091],[0.00000000,0.97217091,0.23427276,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[181.055,64.502,-5.000],[0.00000000,0.97048057,0.24117933,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[183.976,65.286,-5.000],[0.00000000,0.96677357,0.25563424,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.898,66.071,-5.000],[0.00000000,0.96279185,0.27024406,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.822,66.985,-5.000],[0.00000000,0.95781675,0.28737968,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.747,67.898,-5.000],[0.00000000,0.95238560,0.30489615,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.972,68.753,-5.000],[0.00000000,0.94611918,0.32381862,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.198,69.608,-5.000],[0.00000000,0.93922686,0.34329712,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.724,70.404,-5.000],[0.00000000,0.93081449,0.36549197,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.250,71.200,-5.000],[0.00000000,0.92146024,0.38847268,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.525,71.737,-5.000],[0.00000000,0.92179092,0.38768738,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,0.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,5.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,6.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,15.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_357()
    MoveL [[175.933,58.738,6.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.933,58.738,5.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.933,58.738,0.000],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[178.366,59.440,-1.583],[0.00000000,0.97106720,0.23880638,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.583,59.791,-2.374],[0.00000000,0.97457449,0.22406376,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[180.799,60.142,-3.166],[0.00000000,0.97785797,0.20926968,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[183.300,60.545,-4.749],[0.00000000,0.98053906,0.19632411,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[183.697,60.609,-5.000],[0.00000000,0.98010884,0.19846075,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[188.086,61.316,-5.000],[0.00000000,0.97498438,0.22227340,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.017,61.843,-5.000],[0.00000000,0.97045896,0.24126625,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.947,62.370,-5.000],[0.00000000,0.96543446,0.26064593,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.167,62.839,-5.000],[0.00000000,0.95962937,0.28126762,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.386,63.307,-5.000],[0.00000000,0.95316365,0.30245506,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.048,63.730,-5.000],[0.00000000,0.94551505,0.32557839,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.229,63.928,-5.000],[0.00000000,0.93774374,0.34732792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.409,64.126,-5.000],[0.00000000,0.92936942,0.36915102,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.158,64.249,-5.000],[0.00000000,0.92821516,0.37204384,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[217.731,64.834,-2.737],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,0.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,5.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,6.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,15.000],[0.00000000,0.92258539,0.38579295,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_358()
    MoveL [[229.730,98.775,6.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.730,98.775,5.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.730,98.775,0.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[225.196,102.918,-3.839],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.825,104.172,-5.000],[0.00000000,0.64121240,0.76736345,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[223.264,104.684,-5.000],[0.00000000,0.64465934,0.76446997,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.445,106.566,-5.000],[0.00000000,0.64890429,0.76087004,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.627,108.448,-5.000],[0.00000000,0.64690762,0.76256838,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.134,112.277,-5.000],[0.00000000,0.64328568,0.76562624,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.787,116.169,-5.000],[0.00000000,0.64018255,0.76822282,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.585,120.125,-5.000],[0.00000000,0.63754664,0.77041176,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.529,124.143,-5.000],[0.00000000,0.63532894,0.77224164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.619,128.222,-5.000],[0.00000000,0.63348222,0.77375725,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.855,132.361,-5.000],[0.00000000,0.63196055,0.77500055,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.238,136.560,-5.000],[0.00000000,0.63071895,0.77601134,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.766,140.818,-5.000],[0.00000000,0.62971318,0.77682772,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.440,145.134,-5.000],[0.00000000,0.62889969,0.77748645,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.259,149.506,-5.000],[0.00000000,0.62823559,0.77802316,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[190.449,151.268,-5.000],[0.00000000,0.62275434,0.78241743,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[189.223,153.935,-3.166],[0.00000000,0.61443014,0.78897123,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.944,158.458,0.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.944,158.458,5.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.944,158.458,6.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.944,158.458,15.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_359()
    MoveL [[236.455,102.340,6.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.455,102.340,5.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[236.455,102.340,0.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[230.550,107.736,-5.000],[0.00000000,0.63462328,0.77282164,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.100,109.975,-5.000],[0.00000000,0.63541248,0.77217290,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.434,113.421,-5.000],[0.00000000,0.62827270,0.77799320,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.901,116.934,-5.000],[0.00000000,0.62439330,0.78111011,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.502,120.515,-5.000],[0.00000000,0.62105261,0.78376888,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.236,124.164,-5.000],[0.00000000,0.61819916,0.78602150,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.105,127.881,-5.000],[0.00000000,0.61578415,0.78791490,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.107,131.666,-5.000],[0.00000000,0.61376056,0.78949223,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.242,135.519,-5.000],[0.00000000,0.61208267,0.79079379,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.511,139.439,-5.000],[0.00000000,0.61070562,0.79185772,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.914,143.428,-5.000],[0.00000000,0.60958528,0.79272050,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.451,147.484,-5.000],[0.00000000,0.60867806,0.79341730,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.121,151.608,-5.000],[0.00000000,0.60794097,0.79398222,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.600,154.511,-5.000],[0.00000000,0.60532846,0.79597579,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[192.925,155.800,-4.091],[0.00000000,0.60418152,0.79684672,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[189.980,161.645,0.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.980,161.645,5.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.980,161.645,6.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.980,161.645,15.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_360()
    MoveL [[239.401,109.358,6.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.401,109.358,5.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.401,109.358,0.000],[0.00000000,0.63271792,0.77438236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[233.496,114.754,-5.000],[0.00000000,0.62595290,0.77986087,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[232.936,115.266,-5.000],[0.00000000,0.62530860,0.78037757,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[229.241,118.393,-5.000],[0.00000000,0.60771169,0.79415773,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.668,121.591,-5.000],[0.00000000,0.60356304,0.79731528,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.217,124.861,-5.000],[0.00000000,0.59998090,0.80001433,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.888,128.204,-5.000],[0.00000000,0.59691434,0.80230498,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.680,131.620,-5.000],[0.00000000,0.59431501,0.80423235,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.594,135.111,-5.000],[0.00000000,0.59213627,0.80583785,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.629,138.676,-5.000],[0.00000000,0.59033257,0.80716012,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.785,142.318,-5.000],[0.00000000,0.58885907,0.80823573,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.063,146.037,-5.000],[0.00000000,0.58767138,0.80909971,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.462,149.834,-5.000],[0.00000000,0.58672545,0.80978593,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.983,153.710,-5.000],[0.00000000,0.58597755,0.81032729,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[198.129,155.144,-5.000],[0.00000000,0.58574472,0.81049560,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[197.805,155.688,-4.604],[0.00000000,0.58565996,0.81055685,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[196.627,157.665,-3.166],[0.00000000,0.59322100,0.80503966,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.591,159.721,-1.727],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.348,162.189,0.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.348,162.189,5.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.348,162.189,6.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.348,162.189,15.000],[0.00000000,0.60733195,0.79444818,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_361()
    MoveL [[141.562,162.731,6.000],[0.00000000,0.76089469,0.64887539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.562,162.731,5.000],[0.00000000,0.76089469,0.64887539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[141.562,162.731,0.000],[0.00000000,0.76089469,0.64887539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.439,157.196,-3.653],[0.00000000,0.76354764,0.64575150,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.098,155.144,-5.000],[0.00000000,0.76839736,0.63997304,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[144.469,153.988,-5.000],[0.00000000,0.77111048,0.63670137,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[145.436,150.621,-5.000],[0.00000000,0.78250426,0.62264523,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.187,143.408,-5.000],[0.00000000,0.79628283,0.60492450,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.696,135.555,-5.000],[0.00000000,0.80961724,0.58695820,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.969,127.056,-5.000],[0.00000000,0.82076171,0.57127071,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.764,120.051,-5.000],[0.00000000,0.82637911,0.56311416,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.007,117.910,-3.653],[0.00000000,0.82808008,0.56060983,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.572,112.092,0.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[151.572,112.092,5.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.572,112.092,6.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.572,112.092,15.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_362()
    MoveL [[135.984,160.840,6.000],[0.00000000,0.37018484,0.92895812,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.984,160.840,5.000],[0.00000000,0.37018484,0.92895812,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.984,160.840,0.000],[0.00000000,0.37018484,0.92895812,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.861,155.304,-3.653],[0.00000000,0.37399357,0.92743130,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.519,153.252,-5.000],[0.00000000,0.38139675,0.92441145,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[138.832,152.276,-5.000],[0.00000000,0.38490924,0.92295443,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[139.751,149.077,-5.000],[0.00000000,0.40155120,0.91583658,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.429,142.163,-5.000],[0.00000000,0.42200956,0.90659138,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.889,134.567,-5.000],[0.00000000,0.44218086,0.89692591,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.128,126.292,-5.000],[0.00000000,0.45935421,0.88825318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.901,119.481,-5.000],[0.00000000,0.46806732,0.88369281,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.143,117.340,-3.653],[0.00000000,0.47079751,0.88224129,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,0.000],[0.00000000,0.47433150,0.88034631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,5.000],[0.00000000,0.47433150,0.88034631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,6.000],[0.00000000,0.47433150,0.88034631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,15.000],[0.00000000,0.47433150,0.88034631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_363()
    MoveL [[150.594,115.137,6.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.594,115.137,5.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.594,115.137,0.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[149.758,107.181,-5.000],[0.00000000,0.50116498,0.86535175,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[149.679,106.426,-5.000],[0.00000000,0.50133260,0.86525466,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.685,88.957,-5.000],[0.00000000,0.50694720,0.86197711,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.322,70.983,-5.000],[0.00000000,0.51406360,0.85775207,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.591,52.504,-5.000],[0.00000000,0.52072598,0.85372388,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.491,33.519,-5.000],[0.00000000,0.52548213,0.85080464,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[139.363,32.771,-5.000],[0.00000000,0.52561523,0.85072242,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,0.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,5.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,6.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,15.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_364()
    MoveL [[143.733,118.431,6.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.733,118.431,5.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.733,118.431,0.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.897,110.475,-5.000],[0.00000000,0.50076557,0.86558295,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.550,107.175,-5.000],[0.00000000,0.50133281,0.86525454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.570,89.831,-5.000],[0.00000000,0.50694759,0.86197688,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.223,71.975,-5.000],[0.00000000,0.51406393,0.85775187,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.508,53.606,-5.000],[0.00000000,0.52072625,0.85372371,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.425,34.725,-5.000],[0.00000000,0.52548226,0.85080456,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.867,31.454,-5.000],[0.00000000,0.52593248,0.85052632,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,0.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,5.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,6.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,15.000],[0.00000000,0.52701732,0.84985454,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_365()
    MoveL [[136.336,116.635,6.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.336,116.635,5.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.336,116.635,0.000],[0.00000000,0.49939715,0.86637318,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.500,108.679,-5.000],[0.00000000,0.50116538,0.86535152,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[135.421,107.924,-5.000],[0.00000000,0.50133303,0.86525441,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.456,90.706,-5.000],[0.00000000,0.50694799,0.86197664,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.124,72.967,-5.000],[0.00000000,0.51406426,0.85775167,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.425,54.709,-5.000],[0.00000000,0.52072653,0.85372354,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.359,35.931,-5.000],[0.00000000,0.52548238,0.85080448,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[125.231,35.183,-5.000],[0.00000000,0.52561546,0.85072228,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,0.000],[0.00000000,0.52701732,0.84985454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,5.000],[0.00000000,0.52701732,0.84985454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,6.000],[0.00000000,0.52701732,0.84985454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,15.000],[0.00000000,0.52701732,0.84985454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_366()
    MoveL [[79.056,36.860,6.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.056,36.860,5.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[79.056,36.860,0.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.929,29.860,-5.000],[0.00000000,0.75082660,0.66049936,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[83.297,29.196,-5.000],[0.00000000,0.75093827,0.66037241,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[86.307,23.655,-5.000],[0.00000000,0.75440518,0.65640903,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.558,17.476,-5.000],[0.00000000,0.75834279,0.65185598,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.054,10.654,-5.000],[0.00000000,0.76156283,0.64809108,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.766,7.238,-5.000],[0.00000000,0.76157251,0.64807971,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[96.796,3.186,-2.167],[0.00000000,0.76158399,0.64806622,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.377,0.100,0.000],[0.00000000,0.76014574,0.64975261,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[98.377,0.100,5.000],[0.00000000,0.76014574,0.64975261,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.377,0.100,6.000],[0.00000000,0.76014574,0.64975261,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[98.377,0.100,15.000],[0.00000000,0.76014574,0.64975261,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_367()
    MoveL [[71.545,35.628,6.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.545,35.628,5.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[71.545,35.628,0.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[75.418,28.628,-5.000],[0.00000000,0.75056119,0.66080095,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.025,25.725,-5.000],[0.00000000,0.75093942,0.66037110,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.984,20.278,-5.000],[0.00000000,0.75440694,0.65640702,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[83.195,14.174,-5.000],[0.00000000,0.75834373,0.65185488,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.659,7.415,-5.000],[0.00000000,0.76067795,0.64912945,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[86.752,7.233,-5.000],[0.00000000,0.76069228,0.64911266,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[90.375,0.100,0.000],[0.00000000,0.76125133,0.64845694,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[90.375,0.100,5.000],[0.00000000,0.76125133,0.64845694,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[90.375,0.100,6.000],[0.00000000,0.76125133,0.64845694,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[90.375,0.100,15.000],[0.00000000,0.76125133,0.64845694,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_368()
    MoveL [[66.512,29.918,6.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[66.512,29.918,5.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[66.512,29.918,0.000],[0.00000000,0.74964832,0.66183638,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[70.386,22.918,-5.000],[0.00000000,0.75082875,0.66049693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[70.753,22.254,-5.000],[0.00000000,0.75094062,0.66036974,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[73.661,16.900,-5.000],[0.00000000,0.75440875,0.65640494,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.833,10.873,-5.000],[0.00000000,0.75834470,0.65185376,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.706,7.218,-5.000],[0.00000000,0.75923635,0.65081500,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.264,4.176,-2.864],[0.00000000,0.75997741,0.64994949,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.357,0.100,0.000],[0.00000000,0.75985012,0.65009830,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[82.357,0.100,5.000],[0.00000000,0.75985012,0.65009830,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.357,0.100,6.000],[0.00000000,0.75985012,0.65009830,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[82.357,0.100,15.000],[0.00000000,0.75985012,0.65009830,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_369()
    MoveL [[91.852,0.100,6.000],[0.00000000,0.58994107,0.80744630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.852,0.100,5.000],[0.00000000,0.58994107,0.80744630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[91.852,0.100,0.000],[0.00000000,0.58994107,0.80744630,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[89.246,2.660,-2.283],[0.00000000,0.59931779,0.80051121,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.291,5.848,-5.000],[0.00000000,0.60913317,0.79306795,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.768,7.490,-5.000],[0.00000000,0.61415411,0.78918611,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.463,12.401,-5.000],[0.00000000,0.62524095,0.78043178,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.334,17.393,-5.000],[0.00000000,0.63638451,0.77137199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.379,22.465,-5.000],[0.00000000,0.64756215,0.76201264,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[69.874,25.881,-5.000],[0.00000000,0.65312428,0.75725074,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.599,27.618,-3.653],[0.00000000,0.65594058,0.75481253,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.213,32.382,0.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[65.213,32.382,5.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.213,32.382,6.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.213,32.382,15.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_370()
    MoveL [[100.154,0.100,6.000],[0.00000000,0.58228859,0.81298217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.154,0.100,5.000],[0.00000000,0.58228859,0.81298217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[100.154,0.100,0.000],[0.00000000,0.58228859,0.81298217,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[98.051,2.090,-1.809],[0.00000000,0.58999526,0.80740671,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.478,5.736,-5.000],[0.00000000,0.60035426,0.79973418,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[93.510,6.724,-5.000],[0.00000000,0.60314469,0.79763179,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[89.143,11.434,-5.000],[0.00000000,0.61415348,0.78918661,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.948,16.220,-5.000],[0.00000000,0.62524035,0.78043226,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.926,21.082,-5.000],[0.00000000,0.63638395,0.77137246,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.077,26.019,-5.000],[0.00000000,0.64756163,0.76201308,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[74.675,29.294,-5.000],[0.00000000,0.65304494,0.75731916,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.401,31.032,-3.653],[0.00000000,0.65594034,0.75481274,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.014,35.795,0.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[70.014,35.795,5.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.014,35.795,6.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[70.014,35.795,15.000],[0.00000000,0.65873342,0.75237642,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_371()
    MoveL [[31.706,29.162,6.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.706,29.162,5.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.706,29.162,0.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.517,37.121,-5.000],[0.00000000,0.50058182,0.86568923,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.594,37.876,-5.000],[0.00000000,0.50082725,0.86554726,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.037,50.418,-5.000],[0.00000000,0.50965506,0.86037883,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.759,62.435,-5.000],[0.00000000,0.52209305,0.85288853,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.763,73.928,-5.000],[0.00000000,0.53549842,0.84453623,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.051,84.898,-5.000],[0.00000000,0.54995235,0.83519603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.624,95.347,-5.000],[0.00000000,0.56139677,0.82754678,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.819,96.080,-5.000],[0.00000000,0.56174012,0.82731375,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,0.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,5.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,6.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,15.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_372()
    MoveL [[38.579,25.890,6.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.579,25.890,5.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.579,25.890,0.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.389,33.849,-5.000],[0.00000000,0.49999607,0.86602767,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.725,37.150,-5.000],[0.00000000,0.50082636,0.86554778,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.146,49.502,-5.000],[0.00000000,0.50965306,0.86038001,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.839,61.313,-5.000],[0.00000000,0.52209056,0.85289006,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.804,72.583,-5.000],[0.00000000,0.53549532,0.84453820,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.041,83.312,-5.000],[0.00000000,0.54994850,0.83519857,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.550,93.500,-5.000],[0.00000000,0.56139464,0.82754822,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.405,96.706,-5.000],[0.00000000,0.56255659,0.82675878,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,0.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,5.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,6.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,15.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_373()
    MoveL [[45.969,27.710,6.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.969,27.710,5.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.969,27.710,0.000],[0.00000000,0.49799246,0.86718136,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.780,35.669,-5.000],[0.00000000,0.50058017,0.86569018,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[46.856,36.424,-5.000],[0.00000000,0.50082544,0.86554831,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.256,48.586,-5.000],[0.00000000,0.50965099,0.86038123,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.919,60.191,-5.000],[0.00000000,0.52208798,0.85289164,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.845,71.238,-5.000],[0.00000000,0.53549209,0.84454025,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.032,81.726,-5.000],[0.00000000,0.54994445,0.83520123,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.476,91.653,-5.000],[0.00000000,0.56139240,0.82754974,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[56.672,92.386,-5.000],[0.00000000,0.56173614,0.82731645,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,0.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,5.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,6.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,15.000],[0.00000000,0.56535333,0.82484884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_374()
    MoveL [[69.342,94.633,6.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.342,94.633,5.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.342,94.633,0.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.780,97.102,-1.583],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.217,99.571,-3.166],[0.00000000,0.55871860,0.82935729,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.855,102.078,-4.749],[0.00000000,0.56374762,0.82594711,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[67.797,102.476,-5.000],[0.00000000,0.56148869,0.82748441,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[67.365,105.466,-5.000],[0.00000000,0.54432329,0.83887553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.828,108.796,-5.000],[0.00000000,0.52695599,0.84989257,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.292,112.126,-5.000],[0.00000000,0.50921132,0.86064153,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.643,115.839,-5.000],[0.00000000,0.49171474,0.87075635,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.995,119.553,-5.000],[0.00000000,0.47381038,0.88062689,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.235,123.649,-5.000],[0.00000000,0.45594956,0.89000562,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.475,127.746,-5.000],[0.00000000,0.43763028,0.89915501,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.604,132.226,-5.000],[0.00000000,0.41918067,0.90790284,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.733,136.706,-5.000],[0.00000000,0.40019735,0.91642898,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.242,139.138,-5.000],[0.00000000,0.38799252,0.92166252,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.750,141.570,-5.000],[0.00000000,0.37560888,0.92677827,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.259,144.001,-5.000],[0.00000000,0.36303906,0.93177392,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.768,146.433,-5.000],[0.00000000,0.35027490,0.93664694,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[59.579,147.168,-5.000],[0.00000000,0.34921842,0.93704135,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,0.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,5.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,6.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,15.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_375()
    MoveL [[65.630,92.269,6.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.630,92.269,5.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.630,92.269,0.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.175,98.650,-4.091],[0.00000000,0.54103275,0.84100153,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[63.846,100.067,-5.000],[0.00000000,0.53360014,0.84573689,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[63.343,102.233,-5.000],[0.00000000,0.52211133,0.85287734,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.840,104.399,-5.000],[0.00000000,0.51045956,0.85990176,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.062,107.657,-5.000],[0.00000000,0.49460449,0.86911817,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.283,110.915,-5.000],[0.00000000,0.47842545,0.87812817,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.393,114.556,-5.000],[0.00000000,0.46216242,0.88679530,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.503,118.198,-5.000],[0.00000000,0.44553206,0.89526599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.501,122.223,-5.000],[0.00000000,0.42869826,0.90344773,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.500,126.248,-5.000],[0.00000000,0.41143766,0.91143791,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.387,130.657,-5.000],[0.00000000,0.39385809,0.91917126,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.274,135.065,-5.000],[0.00000000,0.37577028,0.92671285,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.049,139.858,-5.000],[0.00000000,0.35737182,0.93396220,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.825,144.650,-5.000],[0.00000000,0.33835318,0.94101920,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.000,147.864,-5.000],[0.00000000,0.33826606,0.94105051,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,0.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,5.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,6.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,15.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_376()
    MoveL [[61.259,92.790,6.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.259,92.790,5.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.259,92.790,0.000],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.696,95.259,-1.583],[0.00000000,0.54186501,0.84046553,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.133,97.729,-3.166],[0.00000000,0.52290544,0.85239070,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[59.743,98.933,-3.957],[0.00000000,0.50720232,0.86182702,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[59.352,100.138,-4.749],[0.00000000,0.49130956,0.87098503,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[59.228,100.520,-5.000],[0.00000000,0.48942571,0.87204500,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[58.315,103.332,-5.000],[0.00000000,0.47544160,0.87974729,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.295,106.517,-5.000],[0.00000000,0.46126092,0.88726454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.275,109.703,-5.000],[0.00000000,0.44680084,0.89463345,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.143,113.273,-5.000],[0.00000000,0.43188101,0.90193059,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.011,116.843,-5.000],[0.00000000,0.41662843,0.90907687,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.767,120.796,-5.000],[0.00000000,0.40089905,0.91612224,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.524,124.750,-5.000],[0.00000000,0.38477044,0.92301230,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.169,129.087,-5.000],[0.00000000,0.36811748,0.92977929,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.814,133.425,-5.000],[0.00000000,0.35097883,0.93638340,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.348,138.146,-5.000],[0.00000000,0.33892505,0.94081338,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.882,142.867,-5.000],[0.00000000,0.32633278,0.94525495,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[45.693,143.602,-5.000],[0.00000000,0.32735065,0.94490293,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,0.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,5.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,6.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,15.000],[0.00000000,0.33805603,0.94112599,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_377()
    MoveL [[30.009,185.004,6.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.009,185.004,5.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.009,185.004,0.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.283,191.285,-4.071],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[27.889,192.718,-5.000],[0.00000000,0.34915855,0.93706366,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.688,193.450,-5.000],[0.00000000,0.35881957,0.93340694,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.525,194.561,-5.000],[0.00000000,0.38225705,0.92405603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[27.361,195.672,-5.000],[0.00000000,0.40532629,0.91417208,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[27.035,197.894,-5.000],[0.00000000,0.42279111,0.90622716,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.655,200.471,-5.000],[0.00000000,0.43964827,0.89817003,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.275,203.049,-5.000],[0.00000000,0.45600338,0.88997804,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.840,205.991,-5.000],[0.00000000,0.47184521,0.88168140,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.404,208.933,-5.000],[0.00000000,0.48727112,0.87325074,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.911,212.245,-5.000],[0.00000000,0.50231478,0.86468483,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.418,215.557,-5.000],[0.00000000,0.51700677,0.85598131,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.866,219.241,-5.000],[0.00000000,0.53138824,0.84712841,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.315,222.926,-5.000],[0.00000000,0.54546772,0.83813183,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.531,228.141,-5.000],[0.00000000,0.56320966,0.82631403,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[22.471,228.539,-4.749],[0.00000000,0.56454478,0.82540244,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[22.094,231.043,-3.166],[0.00000000,0.56080669,0.82794677,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.571,233.521,-1.583],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,0.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,5.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,6.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,15.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_378()
    MoveL [[37.600,184.436,6.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.600,184.436,5.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.600,184.436,0.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.479,192.150,-5.000],[0.00000000,0.33177277,0.94335933,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.600,195.350,-5.000],[0.00000000,0.33245400,0.94311947,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.046,197.447,-5.000],[0.00000000,0.35397348,0.93525546,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.492,199.543,-5.000],[0.00000000,0.37483385,0.92709201,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.878,202.019,-5.000],[0.00000000,0.39526077,0.91856895,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.264,204.496,-5.000],[0.00000000,0.41513774,0.90975857,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.590,207.352,-5.000],[0.00000000,0.43376543,0.90102583,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.915,210.208,-5.000],[0.00000000,0.45193878,0.89204895,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.181,213.443,-5.000],[0.00000000,0.46920409,0.88308976,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.447,216.679,-5.000],[0.00000000,0.48608650,0.87391070,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.653,220.294,-5.000],[0.00000000,0.50227729,0.86470661,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.859,223.910,-5.000],[0.00000000,0.51814035,0.85529561,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.156,227.194,-5.000],[0.00000000,0.53055931,0.84764782,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.454,230.477,-5.000],[0.00000000,0.54278789,0.83986982,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[26.150,231.900,-4.091],[0.00000000,0.54802899,0.83645934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,0.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,5.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,6.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,15.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_379()
    MoveL [[43.833,188.804,6.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.833,188.804,5.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.833,188.804,0.000],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.074,195.205,-4.149],[0.00000000,0.33012970,0.94393558,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[41.713,196.518,-5.000],[0.00000000,0.31353521,0.94957658,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.512,197.250,-5.000],[0.00000000,0.30424372,0.95259423,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[40.730,199.221,-5.000],[0.00000000,0.29706619,0.95485689,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[40.340,200.207,-5.000],[0.00000000,0.31037913,0.95061285,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[39.949,201.193,-5.000],[0.00000000,0.32351877,0.94622175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[39.525,202.380,-5.000],[0.00000000,0.33593677,0.94188454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[39.100,203.567,-5.000],[0.00000000,0.34819882,0.93742071,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[38.252,205.942,-5.000],[0.00000000,0.37227629,0.92812196,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.339,208.712,-5.000],[0.00000000,0.39402592,0.91909933,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.427,211.482,-5.000],[0.00000000,0.41528099,0.90969319,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.452,214.641,-5.000],[0.00000000,0.43495285,0.90045323,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.476,217.801,-5.000],[0.00000000,0.45420991,0.89089470,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.439,221.347,-5.000],[0.00000000,0.47232127,0.88142647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.402,224.894,-5.000],[0.00000000,0.49007891,0.87167807,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.995,229.930,-5.000],[0.00000000,0.51103581,0.85955942,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[30.887,230.318,-4.749],[0.00000000,0.51262759,0.85861106,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[30.546,231.537,-3.957],[0.00000000,0.52388954,0.85178621,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[30.206,232.757,-3.166],[0.00000000,0.53505105,0.84481973,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[29.682,235.235,-1.583],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,0.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,5.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,6.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,15.000],[0.00000000,0.54853450,0.83612792,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_380()
    MoveL [[21.071,118.435,6.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.071,118.435,5.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.071,118.435,0.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.004,112.688,-3.653],[0.00000000,0.59620222,0.80283430,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.574,110.576,-5.000],[0.00000000,0.59942996,0.80042721,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.491,105.255,-5.000],[0.00000000,0.60752032,0.79430414,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.858,98.591,-5.000],[0.00000000,0.62226370,0.78280770,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.998,95.549,-5.000],[0.00000000,0.63432735,0.77306456,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.110,92.702,-5.000],[0.00000000,0.64521538,0.76400073,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.195,90.050,-5.000],[0.00000000,0.65724694,0.75367530,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.255,87.595,-5.000],[0.00000000,0.67057592,0.74184091,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.291,85.338,-5.000],[0.00000000,0.68537268,0.72819248,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.306,83.280,-5.000],[0.00000000,0.70181998,0.71235434,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[10.405,81.609,-5.000],[0.00000000,0.71601846,0.69808134,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[10.304,81.423,-4.868],[0.00000000,0.71758421,0.69647175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[9.797,80.570,-4.247],[0.00000000,0.72975585,0.68370783,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[9.288,79.767,-3.653],[0.00000000,0.73743931,0.67541340,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,0.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,5.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,6.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,15.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_381()
    MoveL [[26.863,117.359,6.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.863,117.359,5.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.863,117.359,0.000],[0.00000000,0.59275272,0.80538451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.796,111.612,-3.653],[0.00000000,0.59620680,0.80283090,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.366,109.501,-5.000],[0.00000000,0.59934909,0.80048777,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.241,103.972,-5.000],[0.00000000,0.60753276,0.79429462,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.546,97.058,-5.000],[0.00000000,0.62227453,0.78279908,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.645,93.873,-5.000],[0.00000000,0.63433444,0.77305874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.707,90.866,-5.000],[0.00000000,0.64522500,0.76399261,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.732,88.038,-5.000],[0.00000000,0.65726011,0.75366381,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.716,85.388,-5.000],[0.00000000,0.67059409,0.74182449,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.659,82.913,-5.000],[0.00000000,0.68539790,0.72816874,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.559,80.613,-5.000],[0.00000000,0.70185510,0.71231974,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.411,78.487,-5.000],[0.00000000,0.71761098,0.69644417,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[15.341,78.369,-5.000],[0.00000000,0.71906215,0.69494577,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[14.818,77.489,-4.360],[0.00000000,0.72977003,0.68369270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[14.212,76.533,-3.653],[0.00000000,0.73744693,0.67540508,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,0.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,5.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,6.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,15.000],[0.00000000,0.74006840,0.67253161,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_382()
    MoveL [[0.100,63.633,6.000],[0.00000000,0.39421525,0.91901814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,63.633,5.000],[0.00000000,0.39421525,0.91901814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,63.633,0.000],[0.00000000,0.39421525,0.91901814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.936,62.352,-1.399],[0.00000000,0.39421525,0.91901814,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.028,62.289,-1.469],[0.00000000,0.37962590,0.92514009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.119,62.225,-1.538],[0.00000000,0.36494151,0.93103045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.210,62.162,-1.608],[0.00000000,0.35016577,0.93668774,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.301,62.098,-1.677],[0.00000000,0.33530238,0.94211056,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.405,62.059,-1.746],[0.00000000,0.32182394,0.94679953,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.509,62.021,-1.816],[0.00000000,0.30828092,0.95129537,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.613,61.982,-1.885],[0.00000000,0.29467609,0.95559720,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.717,61.943,-1.955],[0.00000000,0.28101226,0.95970418,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[3.133,61.789,-2.232],[0.00000000,0.28015714,0.95995415,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[4.000,61.494,-2.805],[0.00000000,0.27891698,0.96031522,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[4.902,61.214,-3.395],[0.00000000,0.27856002,0.96041882,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[5.840,60.949,-4.004],[0.00000000,0.27903714,0.96028031,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[6.814,60.698,-4.633],[0.00000000,0.28030300,0.95991157,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[7.387,60.564,-5.000],[0.00000000,0.28006590,0.95998078,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[7.826,60.462,-5.000],[0.00000000,0.27990852,0.96002668,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[9.963,60.031,-5.000],[0.00000000,0.28862614,0.95744188,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.255,59.658,-5.000],[0.00000000,0.29732663,0.95477583,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.705,59.342,-5.000],[0.00000000,0.30845330,0.95123949,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.315,59.085,-5.000],[0.00000000,0.32188958,0.94677722,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[18.702,58.986,-5.000],[0.00000000,0.32930257,0.94422445,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[19.395,58.937,-5.000],[0.00000000,0.35037959,0.93660779,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[20.088,58.888,-5.000],[0.00000000,0.37135319,0.92849168,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[20.833,58.743,-5.000],[0.00000000,0.38652679,0.92227818,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[21.452,58.623,-4.606],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,0.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,5.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,6.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,15.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_383()
    MoveL [[0.100,58.650,6.000],[0.00000000,0.40283740,0.91527156,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.650,5.000],[0.00000000,0.40283740,0.91527156,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.650,0.000],[0.00000000,0.40283740,0.91527156,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.479,58.375,-0.293],[0.00000000,0.40851358,0.91275224,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[0.858,58.099,-0.586],[0.00000000,0.39301969,0.91953006,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[1.262,57.860,-0.879],[0.00000000,0.37682555,0.92628424,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[1.759,57.566,-1.240],[0.00000000,0.37555415,0.92680045,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[2.700,57.048,-1.911],[0.00000000,0.37225107,0.92813207,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[3.683,56.548,-2.601],[0.00000000,0.36980353,0.92910998,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[4.708,56.065,-3.309],[0.00000000,0.36818994,0.92975060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[5.775,55.598,-4.037],[0.00000000,0.36439587,0.93124414,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[7.210,55.036,-5.000],[0.00000000,0.36684448,0.93028228,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[8.032,54.714,-5.000],[0.00000000,0.36833873,0.92969166,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[10.456,53.898,-5.000],[0.00000000,0.37199472,0.92823485,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.046,53.148,-5.000],[0.00000000,0.37843999,0.92562583,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.802,52.466,-5.000],[0.00000000,0.38754625,0.92185026,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.725,51.850,-5.000],[0.00000000,0.40279075,0.91529209,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.983,51.219,-5.000],[0.00000000,0.40169684,0.91577270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,0.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,5.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,6.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,15.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_384()
    MoveL [[0.100,53.266,6.000],[0.00000000,0.49234498,0.87040015,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.266,5.000],[0.00000000,0.49234498,0.87040015,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.266,0.000],[0.00000000,0.49234498,0.87040015,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.299,53.074,-0.173],[0.00000000,0.49512605,0.86882115,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.399,52.978,-0.259],[0.00000000,0.48067551,0.87689854,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.498,52.883,-0.345],[0.00000000,0.46609451,0.88473494,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.611,52.802,-0.432],[0.00000000,0.45118754,0.89242916,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.723,52.722,-0.518],[0.00000000,0.43615459,0.89987176,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[1.527,52.147,-1.136],[0.00000000,0.43764950,0.89914566,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[2.602,51.431,-1.943],[0.00000000,0.43465423,0.90059741,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[3.723,50.734,-2.768],[0.00000000,0.42922592,0.90319716,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[4.912,50.065,-3.621],[0.00000000,0.43099387,0.90235486,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[6.101,49.397,-4.473],[0.00000000,0.43066722,0.90251080,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.857,49.024,-5.000],[0.00000000,0.43021578,0.90272608,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[7.325,48.794,-5.000],[0.00000000,0.42996169,0.90284713,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[8.657,48.137,-5.000],[0.00000000,0.43159118,0.90206932,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[11.387,46.954,-5.000],[0.00000000,0.43535798,0.90025742,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.289,45.846,-5.000],[0.00000000,0.44185278,0.89708758,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[15.826,45.329,-5.000],[0.00000000,0.44589649,0.89508453,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[17.362,44.812,-5.000],[0.00000000,0.42934858,0.90313886,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[18.107,44.668,-5.000],[0.00000000,0.41522312,0.90971960,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[18.954,44.504,-4.461],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,0.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,5.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,6.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,15.000],[0.00000000,0.39905722,0.91692603,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_385()
    MoveL [[11.710,60.517,6.000],[0.00000000,0.36466341,0.93113941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.710,60.517,5.000],[0.00000000,0.36466341,0.93113941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.710,60.517,0.000],[0.00000000,0.36466341,0.93113941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.653,55.004,-3.653],[0.00000000,0.36455382,0.93118232,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.370,52.972,-5.000],[0.00000000,0.36446239,0.93121811,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.440,47.107,-5.000],[0.00000000,0.36419851,0.93132134,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.026,39.802,-5.000],[0.00000000,0.36366396,0.93153021,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.412,33.089,-5.000],[0.00000000,0.36303075,0.93177716,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.598,26.968,-5.000],[0.00000000,0.36226871,0.93207370,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.584,21.440,-5.000],[0.00000000,0.36133397,0.93243647,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.636,18.532,-5.000],[0.00000000,0.36084788,0.93262469,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.368,16.505,-3.653],[0.00000000,0.36050915,0.93275568,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,0.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,5.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,6.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,15.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_386()
    MoveL [[6.155,58.559,6.000],[0.00000000,0.36466341,0.93113941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.155,58.559,5.000],[0.00000000,0.36466341,0.93113941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.155,58.559,0.000],[0.00000000,0.36466341,0.93113941,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.097,53.046,-3.653],[0.00000000,0.36455381,0.93118232,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.814,51.014,-5.000],[0.00000000,0.36446245,0.93121809,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.886,45.144,-5.000],[0.00000000,0.36419850,0.93132135,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.474,37.832,-5.000],[0.00000000,0.36366395,0.93153021,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.863,31.112,-5.000],[0.00000000,0.36303073,0.93177717,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.052,24.982,-5.000],[0.00000000,0.36226868,0.93207371,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.042,19.443,-5.000],[0.00000000,0.36133389,0.93243649,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.099,16.521,-5.000],[0.00000000,0.36084688,0.93262507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.832,14.495,-3.653],[0.00000000,0.36050910,0.93275570,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,0.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,5.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,6.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,15.000],[0.00000000,0.36020145,0.93287454,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_387()
    MoveL [[29.677,0.100,6.000],[0.00000000,0.39272421,0.91965629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.677,0.100,5.000],[0.00000000,0.39272421,0.91965629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.677,0.100,0.000],[0.00000000,0.39272421,0.91965629,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.273,1.517,-0.921],[0.00000000,0.40305515,0.91517569,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[28.678,4.022,-2.530],[0.00000000,0.42113168,0.90699951,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.897,7.896,-5.000],[0.00000000,0.43220466,0.90177554,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[27.555,9.598,-5.000],[0.00000000,0.43704855,0.89943791,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[26.515,15.937,-5.000],[0.00000000,0.45149880,0.89227173,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.554,23.048,-5.000],[0.00000000,0.46286717,0.88642765,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.672,30.935,-5.000],[0.00000000,0.47203314,0.88158081,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.065,37.455,-5.000],[0.00000000,0.47647654,0.87918718,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.865,39.601,-3.653],[0.00000000,0.47793602,0.87839465,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,0.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,5.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,6.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,15.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_388()
    MoveL [[35.786,0.100,6.000],[0.00000000,0.37661969,0.92636796,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.786,0.100,5.000],[0.00000000,0.37661969,0.92636796,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.786,0.100,0.000],[0.00000000,0.37661969,0.92636796,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.673,0.451,-0.231],[0.00000000,0.37661969,0.92636796,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[35.559,0.803,-0.462],[0.00000000,0.38873024,0.92135162,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[35.464,1.160,-0.693],[0.00000000,0.40077398,0.91617696,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[34.985,2.953,-1.852],[0.00000000,0.40707069,0.91339666,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.426,5.312,-3.368],[0.00000000,0.42115218,0.90698999,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.910,7.872,-5.000],[0.00000000,0.42880303,0.90339801,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.351,10.650,-5.000],[0.00000000,0.43706886,0.89942805,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.341,16.804,-5.000],[0.00000000,0.45150844,0.89226685,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.401,23.766,-5.000],[0.00000000,0.46287211,0.88642507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.532,31.533,-5.000],[0.00000000,0.47203584,0.88157936,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.934,37.953,-5.000],[0.00000000,0.47646092,0.87919565,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.735,40.099,-3.653],[0.00000000,0.47793700,0.87839412,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,0.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,5.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,6.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,15.000],[0.00000000,0.47972249,0.87742027,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_389()
    MoveL [[5.233,34.163,6.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.233,34.163,5.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.233,34.163,0.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[10.818,32.439,-3.653],[0.00000000,0.37784165,0.92587023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.890,31.845,-5.000],[0.00000000,0.37570723,0.92673841,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.448,28.526,-5.000],[0.00000000,0.36375998,0.93149271,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.817,25.760,-5.000],[0.00000000,0.35152824,0.93617728,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.911,25.251,-3.653],[0.00000000,0.34926871,0.93702261,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,0.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,5.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,6.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,15.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_390()
    MoveL [[3.496,28.534,6.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.496,28.534,5.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.496,28.534,0.000],[0.00000000,0.38240904,0.92399314,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.082,26.811,-3.653],[0.00000000,0.37784076,0.92587060,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.153,26.216,-5.000],[0.00000000,0.37574109,0.92672468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.938,22.833,-5.000],[0.00000000,0.36375815,0.93149343,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.545,20.009,-5.000],[0.00000000,0.35148770,0.93619250,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.639,19.499,-3.653],[0.00000000,0.34926776,0.93702296,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,0.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,5.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,6.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,15.000],[0.00000000,0.34431077,0.93885574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_391()
    MoveL [[126.314,5.273,6.000],[0.00000000,0.69333816,0.72061237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.314,5.273,5.000],[0.00000000,0.69333816,0.72061237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.314,5.273,0.000],[0.00000000,0.69333816,0.72061237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.134,10.272,-3.166],[0.00000000,0.68717027,0.72649640,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.511,13.182,-5.000],[0.00000000,0.68021873,0.73300920,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.155,18.157,-5.000],[0.00000000,0.66813019,0.74404438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.798,23.132,-5.000],[0.00000000,0.65576951,0.75496115,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.750,29.284,-5.000],[0.00000000,0.64523470,0.76398441,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.702,35.436,-5.000],[0.00000000,0.63435852,0.77303898,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.775,41.312,-5.000],[0.00000000,0.62358671,0.78175419,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.848,47.188,-5.000],[0.00000000,0.61239077,0.79055521,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.045,52.791,-5.000],[0.00000000,0.60127666,0.79904091,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.242,58.394,-5.000],[0.00000000,0.58962300,0.80767860,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.834,64.810,-5.000],[0.00000000,0.57377590,0.81901234,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.889,69.060,-5.000],[0.00000000,0.57339696,0.81927769,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.126,69.781,-5.000],[0.00000000,0.57601466,0.81743936,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[139.255,73.221,-2.737],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,0.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,5.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,6.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,15.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_392()
    MoveL [[130.164,3.141,6.000],[0.00000000,0.69333816,0.72061237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.164,3.141,5.000],[0.00000000,0.69333816,0.72061237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.164,3.141,0.000],[0.00000000,0.69333816,0.72061237,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.225,9.600,-4.091],[0.00000000,0.69559322,0.71843585,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[131.479,11.033,-5.000],[0.00000000,0.69315451,0.72078903,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[132.471,16.638,-5.000],[0.00000000,0.68347247,0.72997629,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.464,22.243,-5.000],[0.00000000,0.67355139,0.73914040,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.698,28.265,-5.000],[0.00000000,0.66360709,0.74808130,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.931,34.286,-5.000],[0.00000000,0.65333138,0.75707206,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.279,40.009,-5.000],[0.00000000,0.64318099,0.76571419,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.626,45.731,-5.000],[0.00000000,0.63261808,0.77446392,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.088,51.155,-5.000],[0.00000000,0.62215783,0.78289184,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.549,56.578,-5.000],[0.00000000,0.61117180,0.79149797,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.125,61.701,-5.000],[0.00000000,0.59826080,0.80130145,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.700,66.825,-5.000],[0.00000000,0.58461176,0.81131319,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.735,69.978,-5.000],[0.00000000,0.58572961,0.81050653,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,0.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,5.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,6.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,15.000],[0.00000000,0.58842001,0.80855544,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_393()
    MoveL [[134.495,3.930,6.000],[0.00000000,0.82344032,0.56740290,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.495,3.930,5.000],[0.00000000,0.82344032,0.56740290,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.495,3.930,0.000],[0.00000000,0.82344032,0.56740290,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.905,6.429,-1.583],[0.00000000,0.82344032,0.56740290,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.316,8.928,-3.166],[0.00000000,0.83185916,0.55498679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.875,11.398,-4.749],[0.00000000,0.84435205,0.53578878,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[135.964,11.791,-5.000],[0.00000000,0.84517791,0.53448508,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[137.047,16.572,-5.000],[0.00000000,0.85511257,0.51844236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.130,21.353,-5.000],[0.00000000,0.86480412,0.50210938,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.888,24.299,-5.000],[0.00000000,0.87171957,0.49000509,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.646,27.245,-5.000],[0.00000000,0.87849646,0.47774886,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.403,30.191,-5.000],[0.00000000,0.88513370,0.46533679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.161,33.137,-5.000],[0.00000000,0.89163004,0.45276469,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.972,35.922,-5.000],[0.00000000,0.89813902,0.43971161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.783,38.706,-5.000],[0.00000000,0.90449489,0.42648445,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.594,41.491,-5.000],[0.00000000,0.91069570,0.41307789,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.405,44.275,-5.000],[0.00000000,0.91673927,0.39948605,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.268,46.897,-5.000],[0.00000000,0.92277546,0.38533810,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.131,49.518,-5.000],[0.00000000,0.92863816,0.37098676,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.994,52.140,-5.000],[0.00000000,0.93432416,0.35642441,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.857,54.761,-5.000],[0.00000000,0.93982997,0.34164255,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.684,59.676,-5.000],[0.00000000,0.94738485,0.32009678,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.511,64.590,-5.000],[0.00000000,0.95465929,0.29770060,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[151.748,65.311,-5.000],[0.00000000,0.95440832,0.29850421,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,0.000],[0.00000000,0.95172191,0.30696158,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,5.000],[0.00000000,0.95172191,0.30696158,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,6.000],[0.00000000,0.95172191,0.30696158,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,15.000],[0.00000000,0.95172191,0.30696158,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_394()
    MoveL [[132.252,108.353,6.000],[0.00000000,0.98987506,0.14194142,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.252,108.353,5.000],[0.00000000,0.98987506,0.14194142,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.252,108.353,0.000],[0.00000000,0.98987506,0.14194142,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.728,108.142,-1.583],[0.00000000,0.98987506,0.14194142,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.204,107.931,-3.166],[0.00000000,0.99190680,0.12696814,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.672,107.872,-4.749],[0.00000000,0.99243629,0.12276077,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[124.270,107.863,-5.000],[0.00000000,0.99221093,0.12456915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[121.104,107.790,-5.000],[0.00000000,0.99031418,0.13884459,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.937,107.717,-5.000],[0.00000000,0.98819707,0.15318797,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.609,107.591,-5.000],[0.00000000,0.98458367,0.17491425,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.280,107.464,-5.000],[0.00000000,0.98043739,0.19683121,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.254,107.318,-5.000],[0.00000000,0.97566664,0.21925923,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.227,107.172,-5.000],[0.00000000,0.97028980,0.24194565,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.500,107.005,-5.000],[0.00000000,0.96416489,0.26530373,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.773,106.838,-5.000],[0.00000000,0.95732686,0.28900739,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.341,106.649,-5.000],[0.00000000,0.94964677,0.31332253,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[88.625,106.554,-5.000],[0.00000000,0.94186574,0.33598948,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[86.908,106.460,-5.000],[0.00000000,0.93347421,0.35864454,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[86.158,106.344,-5.000],[0.00000000,0.93152337,0.36368146,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[83.511,105.936,-3.326],[0.00000000,0.92442180,0.38137164,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,0.000],[0.00000000,0.92442180,0.38137164,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,5.000],[0.00000000,0.92442180,0.38137164,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,6.000],[0.00000000,0.92442180,0.38137164,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,15.000],[0.00000000,0.92442180,0.38137164,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_395()
    MoveL [[134.072,104.346,6.000],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.072,104.346,5.000],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.072,104.346,0.000],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.550,103.800,-4.091],[0.00000000,0.99833537,-0.05767567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[126.101,103.672,-5.000],[0.00000000,0.99799244,-0.06333310,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[122.241,103.330,-5.000],[0.00000000,0.99691575,-0.07847922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.381,102.988,-5.000],[0.00000000,0.99559569,-0.09375090,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.111,102.564,-5.000],[0.00000000,0.99380465,-0.11114099,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.841,102.139,-5.000],[0.00000000,0.99167373,-0.12877581,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.886,101.697,-5.000],[0.00000000,0.98925066,-0.14622973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.931,101.254,-5.000],[0.00000000,0.98645732,-0.16401815,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.291,100.794,-5.000],[0.00000000,0.98337097,-0.18160820,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.651,100.333,-5.000],[0.00000000,0.97986679,-0.19965241,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.325,99.854,-5.000],[0.00000000,0.97577119,-0.21879346,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.000,99.375,-5.000],[0.00000000,0.97113116,-0.23854615,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.720,98.870,-5.000],[0.00000000,0.97130254,-0.23784740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,0.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,5.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,6.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,15.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_396()
    MoveL [[132.943,100.092,6.000],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.943,100.092,5.000],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.943,100.092,0.000],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.420,99.880,-1.583],[0.00000000,0.99826506,-0.05888020,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.896,99.669,-3.166],[0.00000000,0.99915007,-0.04122058,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.393,99.280,-4.749],[0.00000000,0.99940404,-0.03451897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[124.996,99.218,-5.000],[0.00000000,0.99935072,-0.03602982,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[118.824,98.259,-5.000],[0.00000000,0.99821786,-0.05967505,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.613,97.537,-5.000],[0.00000000,0.99712374,-0.07579080,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.402,96.814,-5.000],[0.00000000,0.99574360,-0.09216660,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.519,96.076,-5.000],[0.00000000,0.99413514,-0.10814493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.635,95.337,-5.000],[0.00000000,0.99222243,-0.12447749,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.082,94.583,-5.000],[0.00000000,0.99010500,-0.14032852,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.528,93.828,-5.000],[0.00000000,0.98765263,-0.15665979,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.310,93.059,-5.000],[0.00000000,0.98491314,-0.17304943,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[90.701,92.675,-5.000],[0.00000000,0.98087955,-0.19461580,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[89.092,92.290,-5.000],[0.00000000,0.97633185,-0.21627788,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[88.341,92.175,-5.000],[0.00000000,0.97530844,-0.22084711,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[85.821,91.786,-3.406],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,0.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,5.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,6.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,15.000],[0.00000000,0.97171363,-0.23616228,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_397()
    MoveL [[28.340,214.803,6.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.340,214.803,5.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.340,214.803,0.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.511,216.555,-1.583],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.682,218.307,-3.166],[0.00000000,0.96520333,-0.26150055,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[23.711,219.120,-3.957],[0.00000000,0.96926603,-0.24601497,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[22.740,219.932,-4.749],[0.00000000,0.97308623,-0.23044127,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[22.432,220.191,-5.000],[0.00000000,0.97335769,-0.22929197,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[19.627,222.539,-5.000],[0.00000000,0.97579491,-0.21868768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.380,227.405,-5.000],[0.00000000,0.97947824,-0.20154996,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.945,232.901,-5.000],[0.00000000,0.98373151,-0.17964496,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.333,236.834,-5.000],[0.00000000,0.98625177,-0.16524967,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.321,239.025,-3.141],[0.00000000,0.98762415,-0.15683924,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,0.000],[0.00000000,0.98979731,-0.14248257,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,5.000],[0.00000000,0.98979731,-0.14248257,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,6.000],[0.00000000,0.98979731,-0.14248257,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,15.000],[0.00000000,0.98979731,-0.14248257,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_398()
    MoveL [[32.276,216.772,6.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.276,216.772,5.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.276,216.772,0.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.550,221.300,-4.091],[0.00000000,0.95894527,-0.28359121,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[26.525,222.332,-5.000],[0.00000000,0.96040393,-0.27861135,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[23.072,225.808,-5.000],[0.00000000,0.96520277,-0.26150260,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.409,230.933,-5.000],[0.00000000,0.97046079,-0.24125888,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.559,236.673,-5.000],[0.00000000,0.97624600,-0.21666506,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.041,239.851,-5.000],[0.00000000,0.97945731,-0.20165163,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.522,243.028,-5.000],[0.00000000,0.98253511,-0.18607727,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[8.141,243.531,-5.000],[0.00000000,0.98307886,-0.18318287,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[5.720,246.715,-2.500],[0.00000000,0.98638076,-0.16447798,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,0.000],[0.00000000,0.98941729,-0.14509800,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,5.000],[0.00000000,0.98941729,-0.14509800,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,6.000],[0.00000000,0.98941729,-0.14509800,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,15.000],[0.00000000,0.98941729,-0.14509800,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_399()
    MoveL [[34.075,220.789,6.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.075,220.789,5.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.075,220.789,0.000],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.246,222.541,-1.583],[0.00000000,0.96068881,-0.27762747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[31.332,223.417,-2.374],[0.00000000,0.95630822,-0.29236038,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[30.418,224.293,-3.166],[0.00000000,0.95170170,-0.30702422,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[28.818,226.256,-4.749],[0.00000000,0.94718269,-0.32069448,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[28.564,226.568,-5.000],[0.00000000,0.94770649,-0.31914323,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[26.518,229.078,-5.000],[0.00000000,0.95186999,-0.30650207,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.437,234.460,-5.000],[0.00000000,0.95919127,-0.28275802,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.305,237.452,-5.000],[0.00000000,0.96309051,-0.26917778,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.173,240.444,-5.000],[0.00000000,0.96689582,-0.25517145,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.272,243.259,-5.000],[0.00000000,0.97067994,-0.24037566,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.724,247.032,-2.154],[0.00000000,0.97552837,-0.21987360,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,0.000],[0.00000000,0.97920184,-0.20288853,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,5.000],[0.00000000,0.97920184,-0.20288853,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,6.000],[0.00000000,0.97920184,-0.20288853,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,15.000],[0.00000000,0.97920184,-0.20288853,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_400()
    MoveL [[16.164,249.900,6.000],[0.00000000,0.75602966,-0.65453735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.164,249.900,5.000],[0.00000000,0.75602966,-0.65453735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.164,249.900,0.000],[0.00000000,0.75602966,-0.65453735,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.884,249.113,-0.522],[0.00000000,0.75870409,-0.65143542,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[14.672,245.522,-2.891],[0.00000000,0.75490277,-0.65583673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.467,242.370,-5.000],[0.00000000,0.74312140,-0.66915663,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[13.324,241.995,-5.000],[0.00000000,0.74170688,-0.67072417,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[11.840,238.534,-5.000],[0.00000000,0.72814071,-0.68542768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.220,235.139,-5.000],[0.00000000,0.71424911,-0.69989157,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.465,231.811,-5.000],[0.00000000,0.70008147,-0.71406298,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.575,228.549,-5.000],[0.00000000,0.68569072,-0.72789301,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.640,225.497,-5.000],[0.00000000,0.67178411,-0.74074700,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[4.550,225.355,-4.895],[0.00000000,0.67113224,-0.74133766,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[2.390,222.229,-2.520],[0.00000000,0.66389066,-0.74782965,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,0.000],[0.00000000,0.66399519,-0.74773685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,5.000],[0.00000000,0.66399519,-0.74773685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,6.000],[0.00000000,0.66399519,-0.74773685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,15.000],[0.00000000,0.66399519,-0.74773685,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_401()
    MoveL [[9.967,249.900,6.000],[0.00000000,0.75725124,-0.65312369,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.967,249.900,5.000],[0.00000000,0.75725124,-0.65312369,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.967,249.900,0.000],[0.00000000,0.75725124,-0.65312369,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.129,247.515,-1.580],[0.00000000,0.75282595,-0.65821964,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.864,244.208,-3.793],[0.00000000,0.74170748,-0.67072350,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.103,242.433,-5.000],[0.00000000,0.73432110,-0.67880226,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[6.474,240.963,-5.000],[0.00000000,0.72814098,-0.68542740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[4.956,237.782,-5.000],[0.00000000,0.71424902,-0.69989166,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[4.078,236.117,-5.000],[0.00000000,0.70672443,-0.70748893,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[3.311,234.662,-3.972],[0.00000000,0.70008101,-0.71406343,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[1.538,231.604,-1.763],[0.00000000,0.69112017,-0.72273987,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,0.000],[0.00000000,0.68933627,-0.72444151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,5.000],[0.00000000,0.68933627,-0.72444151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,6.000],[0.00000000,0.68933627,-0.72444151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,15.000],[0.00000000,0.68933627,-0.72444151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_402()
    MoveL [[0.100,240.598,6.000],[0.00000000,0.61889320,-0.78547515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,240.598,5.000],[0.00000000,0.61889320,-0.78547515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,240.598,0.000],[0.00000000,0.61889320,-0.78547515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.628,238.524,-1.337],[0.00000000,0.61889320,-0.78547515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.156,236.451,-2.675],[0.00000000,0.63163137,-0.77526886,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.818,234.416,-4.012],[0.00000000,0.64420126,-0.76485602,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[2.308,232.913,-5.000],[0.00000000,0.64674245,-0.76270847,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_93, tBrush \WObj:=wCanvas;
    MoveL [[3.233,230.070,-5.000],[0.00000000,0.65152760,-0.75862493,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.308,227.151,-5.000],[0.00000000,0.66431899,-0.74744918,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.410,224.413,-5.000],[0.00000000,0.67593469,-0.73696153,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.540,221.853,-5.000],[0.00000000,0.68882617,-0.72492656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.700,219.470,-5.000],[0.00000000,0.70316656,-0.71102517,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.893,217.264,-5.000],[0.00000000,0.71914335,-0.69486174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[9.006,217.078,-5.000],[0.00000000,0.72034410,-0.69361688,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_11, tBrush \WObj:=wCanvas;
    MoveL [[10.122,215.234,-3.653],[0.00000000,0.73207086,-0.68122849,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.279,210.315,0.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.279,210.315,5.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.279,210.315,6.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.279,210.315,15.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_403()
    MoveL [[3.591,249.900,6.000],[0.00000000,0.91573822,-0.40177545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.591,249.900,5.000],[0.00000000,0.91573822,-0.40177545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.591,249.900,0.000],[0.00000000,0.91573822,-0.40177545,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.876,245.038,-3.143],[0.00000000,0.91708213,-0.39869835,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.674,242.176,-5.000],[0.00000000,0.91939272,-0.39334085,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.797,238.147,-5.000],[0.00000000,0.92259186,-0.38577747,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.787,232.032,-5.000],[0.00000000,0.93023792,-0.36695697,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.806,229.267,-5.000],[0.00000000,0.93633862,-0.35109825,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.839,226.699,-5.000],[0.00000000,0.94171672,-0.33640694,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.885,224.329,-5.000],[0.00000000,0.94750059,-0.31975401,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.943,222.157,-5.000],[0.00000000,0.95369433,-0.30077752,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.967,220.262,-5.000],[0.00000000,0.96003382,-0.27988400,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[14.008,220.186,-4.946],[0.00000000,0.96027899,-0.27904168,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[15.078,218.416,-3.653],[0.00000000,0.96535736,-0.26093134,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,0.000],[0.00000000,0.96708626,-0.25444876,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,5.000],[0.00000000,0.96708626,-0.25444876,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,6.000],[0.00000000,0.96708626,-0.25444876,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,15.000],[0.00000000,0.96708626,-0.25444876,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_404()
    MoveL [[0.100,179.033,6.000],[0.00000000,0.96988596,-0.24355949,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,179.033,5.000],[0.00000000,0.96988596,-0.24355949,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,179.033,0.000],[0.00000000,0.96988596,-0.24355949,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.368,178.476,-0.386],[0.00000000,0.96988596,-0.24355949,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[0.637,177.919,-0.773],[0.00000000,0.97562179,-0.21945869,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[0.959,177.391,-1.159],[0.00000000,0.98075884,-0.19522319,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[3.209,173.706,-3.858],[0.00000000,0.98216331,-0.18802988,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.206,172.175,-5.000],[0.00000000,0.98318332,-0.18262133,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.885,169.598,-5.000],[0.00000000,0.98483295,-0.17350521,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.666,165.597,-5.000],[0.00000000,0.98732095,-0.15873674,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.550,161.701,-5.000],[0.00000000,0.98961419,-0.14374892,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.538,157.913,-5.000],[0.00000000,0.99170062,-0.12856860,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.629,154.233,-5.000],[0.00000000,0.99356940,-0.11322475,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.824,150.661,-5.000],[0.00000000,0.99521117,-0.09774824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.122,147.197,-5.000],[0.00000000,0.99661820,-0.08217150,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.522,143.843,-5.000],[0.00000000,0.99751562,-0.07044560,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[28.070,143.319,-5.000],[0.00000000,0.99753952,-0.07010637,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,0.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,5.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,6.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,15.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_405()
    MoveL [[0.100,194.300,6.000],[0.00000000,0.96934595,-0.24569987,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,194.300,5.000],[0.00000000,0.96934595,-0.24569987,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,194.300,0.000],[0.00000000,0.96934595,-0.24569987,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.172,189.950,-3.011],[0.00000000,0.97212777,-0.23445171,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.673,187.144,-5.000],[0.00000000,0.97494676,-0.22243833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[4.442,185.705,-5.000],[0.00000000,0.97633491,-0.21626408,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[6.808,181.565,-5.000],[0.00000000,0.97932564,-0.20229009,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.272,177.530,-5.000],[0.00000000,0.98216308,-0.18803108,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.833,173.600,-5.000],[0.00000000,0.98483275,-0.17350633,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.490,169.775,-5.000],[0.00000000,0.98732078,-0.15873775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.245,166.054,-5.000],[0.00000000,0.98961406,-0.14374982,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.097,162.438,-5.000],[0.00000000,0.99170052,-0.12856936,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.046,158.928,-5.000],[0.00000000,0.99356933,-0.11322536,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.092,155.522,-5.000],[0.00000000,0.99521113,-0.09774869,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.235,152.221,-5.000],[0.00000000,0.99661818,-0.08217177,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.475,149.025,-5.000],[0.00000000,0.99751562,-0.07044570,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.874,146.732,-5.000],[0.00000000,0.99759601,-0.06929786,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,0.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,5.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,6.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,15.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_406()
    MoveL [[2.650,205.304,6.000],[0.00000000,0.96994394,-0.24332849,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.650,205.304,5.000],[0.00000000,0.96994394,-0.24332849,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.650,205.304,0.000],[0.00000000,0.96994394,-0.24332849,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[6.126,198.098,-5.000],[0.00000000,0.97069897,-0.24029878,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.456,197.415,-5.000],[0.00000000,0.97077011,-0.24001122,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.540,193.241,-5.000],[0.00000000,0.97320531,-0.22993788,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.715,189.174,-5.000],[0.00000000,0.97633459,-0.21626551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.980,185.212,-5.000],[0.00000000,0.97932536,-0.20229147,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.335,181.354,-5.000],[0.00000000,0.98216283,-0.18803239,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.780,177.602,-5.000],[0.00000000,0.98483254,-0.17350755,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.315,173.953,-5.000],[0.00000000,0.98732060,-0.15873887,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.941,170.407,-5.000],[0.00000000,0.98961392,-0.14375081,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.656,166.964,-5.000],[0.00000000,0.99170041,-0.12857020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.463,163.623,-5.000],[0.00000000,0.99356926,-0.11322603,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.360,160.383,-5.000],[0.00000000,0.99521108,-0.09774918,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.348,157.245,-5.000],[0.00000000,0.99661816,-0.08217207,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.428,154.207,-5.000],[0.00000000,0.99751561,-0.07044580,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[37.977,153.682,-5.000],[0.00000000,0.99753951,-0.07010654,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,0.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,5.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,6.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,15.000],[0.00000000,0.99778441,-0.06653020,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_407()
    MoveL [[1.084,178.207,6.000],[0.00000000,0.99889565,0.04698394,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.084,178.207,5.000],[0.00000000,0.99889565,0.04698394,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.084,178.207,0.000],[0.00000000,0.99889565,0.04698394,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.963,174.123,-5.000],[0.00000000,0.99903319,0.04396225,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.616,173.736,-5.000],[0.00000000,0.99904577,0.04367555,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[9.662,173.096,-5.000],[0.00000000,0.99942799,0.03381849,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[10.702,172.422,-5.000],[0.00000000,0.99984478,0.01761835,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[12.763,170.970,-5.000],[0.00000000,0.99998976,-0.00452628,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.799,169.377,-5.000],[0.00000000,0.99957801,-0.02904844,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.811,167.642,-5.000],[0.00000000,0.99861519,-0.05260890,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.798,165.760,-5.000],[0.00000000,0.99717206,-0.07515242,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.760,163.731,-5.000],[0.00000000,0.99531876,-0.09664666,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.696,161.553,-5.000],[0.00000000,0.99312257,-0.11707932,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.604,159.223,-5.000],[0.00000000,0.99064627,-0.13645503,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.484,156.742,-5.000],[0.00000000,0.98794707,-0.15479205,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.335,154.107,-5.000],[0.00000000,0.98507613,-0.17211922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.154,151.318,-5.000],[0.00000000,0.98207833,-0.18847322,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.941,148.375,-5.000],[0.00000000,0.97975472,-0.20020160,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.325,147.720,-5.000],[0.00000000,0.97968749,-0.20053037,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,0.000],[0.00000000,0.97897207,-0.20399435,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,5.000],[0.00000000,0.97897207,-0.20399435,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,6.000],[0.00000000,0.97897207,-0.20399435,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,15.000],[0.00000000,0.97897207,-0.20399435,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_408()
    MoveL [[2.542,185.677,6.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.542,185.677,5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.542,185.677,0.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.422,181.594,-5.000],[0.00000000,0.83369412,-0.55222651,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.275,179.900,-5.000],[0.00000000,0.83315782,-0.55303530,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[13.483,179.161,-5.000],[0.00000000,0.82766297,-0.56122546,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[14.679,178.386,-5.000],[0.00000000,0.81846302,-0.57455921,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[17.038,176.724,-5.000],[0.00000000,0.80554300,-0.59253732,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.351,174.915,-5.000],[0.00000000,0.79076958,-0.61211394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.619,172.958,-5.000],[0.00000000,0.77611679,-0.63058919,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.841,170.855,-5.000],[0.00000000,0.76167440,-0.64795996,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.018,168.603,-5.000],[0.00000000,0.74751823,-0.66424130,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.150,166.205,-5.000],[0.00000000,0.73370993,-0.67946283,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.236,163.658,-5.000],[0.00000000,0.72029759,-0.69366518,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.276,160.965,-5.000],[0.00000000,0.70731676,-0.70689674,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.271,158.124,-5.000],[0.00000000,0.69479180,-0.71921093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.221,155.136,-5.000],[0.00000000,0.68273744,-0.73066380,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.125,152.000,-5.000],[0.00000000,0.67394969,-0.73877724,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.803,149.137,-5.000],[0.00000000,0.67310968,-0.73954267,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,0.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,5.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,6.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.849,142.236,15.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_409()
    MoveL [[8.402,190.535,6.000],[0.00000000,0.04698394,-0.99889565,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.402,190.535,5.000],[0.00000000,0.04698394,-0.99889565,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.402,190.535,0.000],[0.00000000,0.04698394,-0.99889565,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.281,186.452,-5.000],[0.00000000,0.04396501,-0.99903307,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[15.934,186.064,-5.000],[0.00000000,0.04367857,-0.99904564,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.303,185.227,-5.000],[0.00000000,0.03382470,-0.99942778,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[18.656,184.350,-5.000],[0.00000000,0.01763502,-0.99984449,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[21.313,182.478,-5.000],[0.00000000,0.00449884,0.99998988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.903,180.453,-5.000],[0.00000000,0.02902057,0.99957881,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.427,178.275,-5.000],[0.00000000,0.05258152,0.99861663,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.884,175.949,-5.000],[0.00000000,0.07512623,0.99717403,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.276,173.475,-5.000],[0.00000000,0.09662214,0.99532114,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.604,170.856,-5.000],[0.00000000,0.11705679,0.99312522,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.867,168.094,-5.000],[0.00000000,0.13643463,0.99064908,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.068,165.188,-5.000],[0.00000000,0.15477380,0.98794993,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.208,162.141,-5.000],[0.00000000,0.17210305,0.98507895,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.288,158.954,-5.000],[0.00000000,0.18845901,0.98208106,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.309,155.625,-5.000],[0.00000000,0.20019497,0.97975608,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.693,154.970,-5.000],[0.00000000,0.20052431,0.97968873,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,0.000],[0.00000000,0.20399435,0.97897207,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,5.000],[0.00000000,0.20399435,0.97897207,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,6.000],[0.00000000,0.20399435,0.97897207,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[48.739,148.069,15.000],[0.00000000,0.20399435,0.97897207,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[96.050,128.942,-5.000],[0.00000000,0.94384405,-0.33039131,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[100.078,128.198,-5.000],[0.00000000,0.94896327,-0.31538662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[104.402,127.301,-5.000],[0.00000000,0.95395479,-0.29995041,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.726,126.404,-5.000],[0.00000000,0.95858564,-0.28480445,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.343,125.354,-5.000],[0.00000000,0.96306496,-0.26926916,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[117.961,124.303,-5.000],[0.00000000,0.96722121,-0.25393530,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.926,122.596,-5.000],[0.00000000,0.97316238,-0.23011951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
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
    MoveL [[82.941,138.594,-5.000],[0.00000000,0.90902273,-0.41674654,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.175,137.850,-5.000],[0.00000000,0.90869023,-0.41747104,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[89.901,136.950,-5.000],[0.00000000,0.91681161,-0.39932001,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.627,136.049,-5.000],[0.00000000,0.92429740,-0.38167305,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.633,134.999,-5.000],[0.00000000,0.93095782,-0.36512673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.639,133.949,-5.000],[0.00000000,0.93713985,-0.34895401,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.924,132.749,-5.000],[0.00000000,0.94309313,-0.33252873,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.209,131.549,-5.000],[0.00000000,0.94863677,-0.31636731,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.773,130.199,-5.000],[0.00000000,0.95395226,-0.29995847,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[119.337,128.849,-5.000],[0.00000000,0.95890425,-0.28372989,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.486,127.565,-5.000],[0.00000000,0.96312608,-0.26905045,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.635,126.280,-5.000],[0.00000000,0.96708533,-0.25445227,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[129.025,125.850,-4.091],[0.00000000,0.96835481,-0.24957755,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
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
    MoveL [[99.216,141.057,-5.000],[0.00000000,0.91720364,-0.39841874,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.200,139.700,-5.000],[0.00000000,0.92444511,-0.38131515,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[107.445,138.197,-5.000],[0.00000000,0.93137232,-0.36406814,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[111.691,136.694,-5.000],[0.00000000,0.93784420,-0.34705656,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.203,135.045,-5.000],[0.00000000,0.94401804,-0.32989383,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.714,133.395,-5.000],[0.00000000,0.94978993,-0.31288829,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.121,132.115,-5.000],[0.00000000,0.95386836,-0.30022517,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.527,130.835,-5.000],[0.00000000,0.95774752,-0.28761032,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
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
    MoveL [[149.781,52.136,-3.653],[0.00000000,0.90324114,-0.42913336,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.763,51.288,-5.000],[0.00000000,0.90285496,-0.42994525,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.762,47.864,-5.000],[0.00000000,0.90128823,-0.43321994,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.010,43.769,-5.000],[0.00000000,0.89835174,-0.43927684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.525,39.850,-5.000],[0.00000000,0.89488535,-0.44629611,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.305,36.109,-5.000],[0.00000000,0.89073550,-0.45452203,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.348,32.548,-5.000],[0.00000000,0.88568489,-0.46428684,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.652,29.167,-5.000],[0.00000000,0.87941681,-0.47605260,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.345,27.045,-5.000],[0.00000000,0.87570952,-0.48283832,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.214,25.972,-3.653],[0.00000000,0.87381393,-0.48626045,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,0.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,5.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,6.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.231,22.973,15.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_414()
    MoveL [[146.682,59.834,6.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.682,59.834,5.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[146.682,59.834,0.000],[0.00000000,0.90384424,-0.42786164,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[152.069,57.564,-3.653],[0.00000000,0.90324101,-0.42913364,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.050,56.716,-5.000],[0.00000000,0.90285722,-0.42994051,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.112,53.266,-5.000],[0.00000000,0.90128790,-0.43322065,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[171.433,49.138,-5.000],[0.00000000,0.89835121,-0.43927793,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.031,45.181,-5.000],[0.00000000,0.89488448,-0.44629784,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.908,41.393,-5.000],[0.00000000,0.89073403,-0.45452490,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.066,37.774,-5.000],[0.00000000,0.88568230,-0.46429179,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.508,34.320,-5.000],[0.00000000,0.87941194,-0.47606159,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.368,32.102,-5.000],[0.00000000,0.87565071,-0.48294495,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.236,31.028,-3.653],[0.00000000,0.87381069,-0.48626626,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,0.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,5.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,6.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.253,28.029,15.000],[0.00000000,0.87170880,-0.49002425,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_415()
    MoveL [[178.084,67.211,6.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.084,67.211,5.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.084,67.211,0.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[174.211,61.100,-4.522],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[173.801,60.453,-5.000],[0.00000000,0.73807486,-0.67471883,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[173.395,59.812,-5.000],[0.00000000,0.74630881,-0.66559985,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[172.710,58.450,-5.000],[0.00000000,0.75602697,-0.65454047,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[172.025,57.089,-5.000],[0.00000000,0.75405250,-0.65681415,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[170.685,54.235,-5.000],[0.00000000,0.75180401,-0.65938663,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.084,48.130,-5.000],[0.00000000,0.73987885,-0.67274013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.570,41.481,-5.000],[0.00000000,0.72840944,-0.68514210,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.126,34.274,-5.000],[0.00000000,0.71544400,-0.69867008,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.742,26.497,-5.000],[0.00000000,0.70116444,-0.71299960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.200,20.969,-5.000],[0.00000000,0.68287213,-0.73053793,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.411,18.142,-3.166],[0.00000000,0.67341367,-0.73926587,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,0.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,5.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,6.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,15.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_416()
    MoveL [[185.509,65.535,6.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.509,65.535,5.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.509,65.535,0.000],[0.00000000,0.72965870,-0.68381151,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.226,58.778,-5.000],[0.00000000,0.73159135,-0.68174343,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.450,55.975,-5.000],[0.00000000,0.73239126,-0.68088401,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[177.980,53.571,-5.000],[0.00000000,0.72672650,-0.68692692,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[176.518,51.012,-5.000],[0.00000000,0.72554028,-0.68817970,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.619,45.425,-5.000],[0.00000000,0.71469534,-0.69943589,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[170.753,39.216,-5.000],[0.00000000,0.70450153,-0.70970247,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.919,32.383,-5.000],[0.00000000,0.69269060,-0.72123486,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.118,24.928,-5.000],[0.00000000,0.67944985,-0.73372195,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.822,18.226,-5.000],[0.00000000,0.66547174,-0.74642304,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[162.350,16.850,-4.091],[0.00000000,0.66260452,-0.74896946,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,0.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,5.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,6.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[160.310,10.631,15.000],[0.00000000,0.66507010,-0.74678093,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_417()
    MoveL [[190.193,59.536,6.000],[0.00000000,0.18702081,-0.98235595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.193,59.536,5.000],[0.00000000,0.18702081,-0.98235595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[190.193,59.536,0.000],[0.00000000,0.18702081,-0.98235595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.203,53.240,-4.659],[0.00000000,0.18702081,-0.98235595,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[185.911,52.779,-5.000],[0.00000000,0.17873190,-0.98389781,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[185.505,52.138,-5.000],[0.00000000,0.16718017,-0.98592636,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[184.720,51.096,-5.000],[0.00000000,0.15710929,-0.98758122,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[183.935,50.054,-5.000],[0.00000000,0.17551035,-0.98447759,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[183.143,48.921,-5.000],[0.00000000,0.19519016,-0.98076542,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[182.351,47.788,-5.000],[0.00000000,0.21467536,-0.97668546,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[181.552,46.521,-5.000],[0.00000000,0.22966554,-0.97326961,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[180.753,45.254,-5.000],[0.00000000,0.24450024,-0.96964923,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.953,43.987,-5.000],[0.00000000,0.25999207,-0.96561075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.154,42.720,-5.000],[0.00000000,0.27532909,-0.96135004,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[178.424,41.412,-5.000],[0.00000000,0.28970956,-0.95711461,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[177.695,40.103,-5.000],[0.00000000,0.30396125,-0.95268440,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[176.816,38.527,-5.000],[0.00000000,0.31867667,-0.94786348,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[175.936,36.950,-5.000],[0.00000000,0.33323506,-0.94284378,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[175.130,35.336,-5.000],[0.00000000,0.34649122,-0.93805322,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[174.325,33.722,-5.000],[0.00000000,0.35962011,-0.93309880,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[173.519,32.107,-5.000],[0.00000000,0.37262371,-0.92798253,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[172.713,30.493,-5.000],[0.00000000,0.38550381,-0.92270624,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[171.908,28.710,-5.000],[0.00000000,0.39758043,-0.91756733,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[171.104,26.926,-5.000],[0.00000000,0.40954472,-0.91229004,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[169.495,23.359,-5.000],[0.00000000,0.43314271,-0.90132535,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.449,20.816,-5.000],[0.00000000,0.44649929,-0.89478399,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.404,18.273,-5.000],[0.00000000,0.45970413,-0.88807213,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[167.251,17.901,-4.749],[0.00000000,0.46162317,-0.88707612,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[166.770,16.729,-3.957],[0.00000000,0.47408499,-0.88047909,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[166.289,15.558,-3.166],[0.00000000,0.48644328,-0.87371216,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[165.499,13.152,-1.583],[0.00000000,0.50229513,-0.86469625,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,0.000],[0.00000000,0.50229513,-0.86469625,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,5.000],[0.00000000,0.50229513,-0.86469625,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,6.000],[0.00000000,0.50229513,-0.86469625,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[164.710,10.745,15.000],[0.00000000,0.50229513,-0.86469625,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_418()
    MoveL [[151.208,10.740,6.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.208,10.740,5.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[151.208,10.740,0.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[155.352,14.862,-3.653],[0.00000000,0.15269361,-0.98827358,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.851,16.410,-5.000],[0.00000000,0.15479977,-0.98794587,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.746,24.561,-5.000],[0.00000000,0.16587837,-0.98614622,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.193,35.020,-5.000],[0.00000000,0.18231050,-0.98324101,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.695,46.240,-5.000],[0.00000000,0.19734062,-0.98033498,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.909,56.535,-5.000],[0.00000000,0.20640404,-0.97846685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.253,58.220,-3.653],[0.00000000,0.20788533,-0.97815320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,0.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,5.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,6.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,15.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_419()
    MoveL [[147.054,14.916,6.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.054,14.916,5.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.054,14.916,0.000],[0.00000000,0.14809752,-0.98897276,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[151.198,19.038,-3.653],[0.00000000,0.15269521,-0.98827333,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.697,20.586,-5.000],[0.00000000,0.15483553,-0.98794026,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.443,28.583,-5.000],[0.00000000,0.16588121,-0.98614574,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.758,38.897,-5.000],[0.00000000,0.18231274,-0.98324059,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.143,49.979,-5.000],[0.00000000,0.19734239,-0.98033463,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.254,60.145,-5.000],[0.00000000,0.20638878,-0.97847007,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.597,61.830,-3.653],[0.00000000,0.20788611,-0.97815304,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,0.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,5.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,6.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[192.179,66.449,15.000],[0.00000000,0.21124919,-0.97743224,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_420()
    MoveL [[184.578,83.705,6.000],[0.00000000,0.22103730,-0.97526535,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.578,83.705,5.000],[0.00000000,0.22103730,-0.97526535,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[184.578,83.705,0.000],[0.00000000,0.22103730,-0.97526535,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[189.511,82.787,-3.136],[0.00000000,0.22103730,-0.97526535,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.443,82.241,-5.000],[0.00000000,0.23242885,-0.97261340,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[193.189,82.103,-5.000],[0.00000000,0.23532304,-0.97191721,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[196.901,81.635,-5.000],[0.00000000,0.22657755,-0.97399313,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[198.757,81.402,-5.000],[0.00000000,0.21144824,-0.97738920,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[200.613,81.168,-5.000],[0.00000000,0.19642971,-0.98051791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[202.356,80.892,-5.000],[0.00000000,0.17867127,-0.98390883,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[204.100,80.616,-5.000],[0.00000000,0.16099346,-0.98695547,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[205.769,80.313,-5.000],[0.00000000,0.14421357,-0.98954659,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[207.438,80.009,-5.000],[0.00000000,0.12751195,-0.99183703,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[209.033,79.678,-5.000],[0.00000000,0.11040275,-0.99388693,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[210.628,79.346,-5.000],[0.00000000,0.09336411,-0.99563203,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[212.150,78.986,-5.000],[0.00000000,0.07585964,-0.99711851,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[213.672,78.627,-5.000],[0.00000000,0.05842064,-0.99829206,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[215.121,78.240,-5.000],[0.00000000,0.04045550,-0.99918134,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[216.570,77.852,-5.000],[0.00000000,0.02255334,-0.99974564,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[217.947,77.437,-5.000],[0.00000000,0.00406287,-0.99999175,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[219.324,77.022,-5.000],[0.00000000,0.01436442,0.99989683,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[220.492,76.625,-5.000],[0.00000000,0.03144373,0.99950552,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[221.661,76.228,-5.000],[0.00000000,0.04847008,0.99882463,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[221.935,76.135,-4.819],[0.00000000,0.05245589,0.99862324,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[223.171,75.663,-3.992],[0.00000000,0.07177410,0.99742091,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[223.788,75.427,-3.579],[0.00000000,0.09378393,0.99559257,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[224.406,75.191,-3.166],[0.00000000,0.11573748,0.99327984,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[224.986,74.873,-2.752],[0.00000000,0.13271339,0.99115446,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[225.566,74.555,-2.339],[0.00000000,0.14965047,0.98873896,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_39, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,0.000],[0.00000000,0.14965047,0.98873896,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,5.000],[0.00000000,0.14965047,0.98873896,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,6.000],[0.00000000,0.14965047,0.98873896,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[228.847,72.754,15.000],[0.00000000,0.14965047,0.98873896,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_421()
    MoveL [[183.373,91.220,6.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.373,91.220,5.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[183.373,91.220,0.000],[0.00000000,0.91838527,-0.39568737,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.238,89.757,-5.000],[0.00000000,0.91682518,-0.39928886,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.500,89.150,-5.000],[0.00000000,0.91617393,-0.40078090,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.305,88.354,-5.000],[0.00000000,0.92259643,-0.38576655,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.109,87.559,-5.000],[0.00000000,0.92850724,-0.37131430,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.683,86.674,-5.000],[0.00000000,0.93092833,-0.36520192,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.104,85.731,-5.000],[0.00000000,0.93381809,-0.35774821,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.370,84.728,-5.000],[0.00000000,0.93611190,-0.35170231,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.484,83.666,-5.000],[0.00000000,0.93782410,-0.34711086,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.443,82.544,-5.000],[0.00000000,0.93895790,-0.34403206,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.249,81.364,-5.000],[0.00000000,0.93950588,-0.34253277,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.901,80.124,-5.000],[0.00000000,0.93945043,-0.34268483,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[225.109,79.496,-5.000],[0.00000000,0.94008709,-0.34093439,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_68, tBrush \WObj:=wCanvas;
    MoveL [[226.400,78.825,-4.091],[0.00000000,0.94074818,-0.33910598,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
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
    MoveL [[203.605,93.950,-5.000],[0.00000000,0.91362374,-0.40656077,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.266,92.732,-5.000],[0.00000000,0.91562041,-0.40204387,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.769,91.452,-5.000],[0.00000000,0.91825450,-0.39599076,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.112,90.110,-5.000],[0.00000000,0.92022533,-0.39138898,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[217.295,88.704,-5.000],[0.00000000,0.92153978,-0.38828395,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.316,87.236,-5.000],[0.00000000,0.92219257,-0.38673099,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.174,85.706,-5.000],[0.00000000,0.92216695,-0.38679208,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[247.896,44.915,-1.770],[0.00000000,0.81160809,-0.58420228,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.806,47.738,-4.385],[0.00000000,0.82350263,-0.56731246,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[244.055,48.373,-5.000],[0.00000000,0.82598042,-0.56369881,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[241.554,50.486,-5.000],[0.00000000,0.83411433,-0.55159159,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[238.140,53.160,-5.000],[0.00000000,0.84408537,-0.53620881,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.563,55.760,-5.000],[0.00000000,0.85343369,-0.52120143,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.823,58.284,-5.000],[0.00000000,0.86218171,-0.50659916,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.919,60.733,-5.000],[0.00000000,0.87035516,-0.49242450,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.851,63.107,-5.000],[0.00000000,0.87798212,-0.47869343,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.619,65.405,-5.000],[0.00000000,0.88509204,-0.46541602,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.223,67.627,-5.000],[0.00000000,0.89171508,-0.45259718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.662,69.773,-5.000],[0.00000000,0.89931535,-0.43730069,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.033,72.995,-5.000],[0.00000000,0.90490926,-0.42560455,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.048,73.834,-3.653],[0.00000000,0.90633989,-0.42254940,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,0.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,5.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,6.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[194.608,75.971,15.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_424()
    MoveL [[249.900,50.970,6.000],[0.00000000,0.98917325,-0.14675243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,50.970,5.000],[0.00000000,0.98917325,-0.14675243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,50.970,0.000],[0.00000000,0.98917325,-0.14675243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.297,51.567,-0.530],[0.00000000,0.98917325,-0.14675243,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.694,52.163,-1.060],[0.00000000,0.99185718,-0.12735517,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.046,52.711,-1.590],[0.00000000,0.99416077,-0.10790907,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.272,55.056,-3.861],[0.00000000,0.99512401,-0.09863165,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.837,56.180,-5.000],[0.00000000,0.99582095,-0.09132708,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.687,57.863,-5.000],[0.00000000,0.99676482,-0.08037341,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.942,60.585,-5.000],[0.00000000,0.99803005,-0.06273773,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.035,63.222,-5.000],[0.00000000,0.99895336,-0.04574041,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.968,65.773,-5.000],[0.00000000,0.99956804,-0.02938939,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.740,68.240,-5.000],[0.00000000,0.99990635,-0.01368571,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.352,70.623,-5.000],[0.00000000,0.99999905,0.00137548,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.805,72.922,-5.000],[0.00000000,0.99987511,0.01580389,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.097,75.137,-5.000],[0.00000000,0.99945942,0.03287661,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.187,78.478,-5.000],[0.00000000,0.99894475,0.04592807,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.202,79.316,-3.653],[0.00000000,0.99878882,0.04920249,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,0.000],[0.00000000,0.99845791,0.05551393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,5.000],[0.00000000,0.99845791,0.05551393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,6.000],[0.00000000,0.99845791,0.05551393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,15.000],[0.00000000,0.99845791,0.05551393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_425()
    MoveL [[112.413,103.784,6.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.413,103.784,5.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.413,103.784,0.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[115.498,98.820,-3.653],[0.00000000,0.96657439,-0.25638633,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.675,97.015,-5.000],[0.00000000,0.96741858,-0.25318233,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.307,89.903,-5.000],[0.00000000,0.97064005,-0.24053669,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.357,81.458,-5.000],[0.00000000,0.97583764,-0.21849692,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.647,73.485,-5.000],[0.00000000,0.98074868,-0.19527424,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.763,67.611,-5.000],[0.00000000,0.98346161,-0.18111669,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.178,65.986,-3.653],[0.00000000,0.98417604,-0.17719344,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,0.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,5.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,6.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,15.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_426()
    MoveL [[117.416,106.894,6.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.416,106.894,5.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.416,106.894,0.000],[0.00000000,0.96519769,-0.26152136,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[120.502,101.930,-3.653],[0.00000000,0.96657396,-0.25638794,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.678,100.124,-5.000],[0.00000000,0.96743855,-0.25310602,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.172,93.225,-5.000],[0.00000000,0.97063921,-0.24054005,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.066,84.997,-5.000],[0.00000000,0.97583683,-0.21850052,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.182,77.244,-5.000],[0.00000000,0.98074793,-0.19527799,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.107,71.589,-5.000],[0.00000000,0.98343932,-0.18123771,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.522,69.964,-3.653],[0.00000000,0.98417570,-0.17719534,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,0.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,5.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,6.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,15.000],[0.00000000,0.98526674,-0.17102470,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_427()
    MoveL [[131.398,37.061,6.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.398,37.061,5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.398,37.061,0.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.400,36.883,-5.000],[0.00000000,0.95409158,-0.29951505,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[122.641,36.866,-5.000],[0.00000000,0.95407913,-0.29955469,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[116.726,36.746,-5.000],[0.00000000,0.95369084,-0.30078859,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.140,36.634,-5.000],[0.00000000,0.95324483,-0.30219910,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.887,36.530,-5.000],[0.00000000,0.95287569,-0.30336103,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.966,36.434,-5.000],[0.00000000,0.95256512,-0.30433485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.378,36.346,-5.000],[0.00000000,0.95230018,-0.30516286,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.123,36.265,-5.000],[0.00000000,0.95207150,-0.30587556,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.202,36.193,-5.000],[0.00000000,0.95191715,-0.30635558,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[66.443,36.188,-5.000],[0.00000000,0.95191299,-0.30636851,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,0.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,5.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,6.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.443,36.135,15.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_428()
    MoveL [[134.115,29.951,6.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.115,29.951,5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.115,29.951,0.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[126.117,29.774,-5.000],[0.00000000,0.95412126,-0.29942049,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.800,29.700,-5.000],[0.00000000,0.95407917,-0.29955458,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.859,29.579,-5.000],[0.00000000,0.95369090,-0.30078842,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.253,29.467,-5.000],[0.00000000,0.95324486,-0.30219901,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.982,29.363,-5.000],[0.00000000,0.95287571,-0.30336098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.046,29.266,-5.000],[0.00000000,0.95256513,-0.30433482,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.445,29.178,-5.000],[0.00000000,0.95230018,-0.30516284,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.180,29.097,-5.000],[0.00000000,0.95207150,-0.30587555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.250,29.025,-5.000],[0.00000000,0.95191715,-0.30635557,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.932,29.003,-5.000],[0.00000000,0.95190307,-0.30639934,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,0.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,5.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,6.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[55.932,28.950,15.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_429()
    MoveL [[131.716,22.728,6.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.716,22.728,5.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[131.716,22.728,0.000],[0.00000000,0.95422266,-0.29909718,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.718,22.550,-5.000],[0.00000000,0.95409164,-0.29951485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[122.959,22.534,-5.000],[0.00000000,0.95407920,-0.29955447,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[116.992,22.412,-5.000],[0.00000000,0.95369095,-0.30078826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.365,22.300,-5.000],[0.00000000,0.95324488,-0.30219892,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[103.076,22.195,-5.000],[0.00000000,0.95287572,-0.30336093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.126,22.098,-5.000],[0.00000000,0.95256514,-0.30433479,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.513,22.010,-5.000],[0.00000000,0.95230019,-0.30516282,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[77.237,21.929,-5.000],[0.00000000,0.95207151,-0.30587554,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[67.298,21.857,-5.000],[0.00000000,0.95191715,-0.30635557,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[66.539,21.852,-5.000],[0.00000000,0.95191299,-0.30636850,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,0.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,5.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,6.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.539,21.799,15.000],[0.00000000,0.95186910,-0.30650485,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_430()
    MoveL [[60.484,17.155,6.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.484,17.155,5.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.484,17.155,0.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.765,22.741,-3.653],[0.00000000,0.63803631,-0.77000628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.131,24.801,-5.000],[0.00000000,0.63804170,-0.77000181,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.006,31.705,-5.000],[0.00000000,0.63805975,-0.76998685,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.481,39.905,-5.000],[0.00000000,0.63809569,-0.76995707,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.191,47.340,-5.000],[0.00000000,0.63813947,-0.76992079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.136,54.011,-5.000],[0.00000000,0.63819399,-0.76987559,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.949,57.859,-5.000],[0.00000000,0.63822573,-0.76984928,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.315,59.918,-3.653],[0.00000000,0.63824272,-0.76983520,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,0.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,5.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,6.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.592,65.503,15.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_431()
    MoveL [[54.854,15.422,6.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.854,15.422,5.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[54.854,15.422,0.000],[0.00000000,0.63802916,-0.77001220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[53.135,21.009,-3.653],[0.00000000,0.63803631,-0.77000628,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.501,23.068,-5.000],[0.00000000,0.63804170,-0.77000181,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.376,29.972,-5.000],[0.00000000,0.63805975,-0.76998685,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.852,38.171,-5.000],[0.00000000,0.63809569,-0.76995707,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.562,45.606,-5.000],[0.00000000,0.63813947,-0.76992079,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.506,52.276,-5.000],[0.00000000,0.63819399,-0.76987559,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.320,56.123,-5.000],[0.00000000,0.63822573,-0.76984928,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.685,58.182,-3.653],[0.00000000,0.63824272,-0.76983520,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,0.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,5.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,6.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.963,63.767,15.000],[0.00000000,0.63826106,-0.76981999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_432()
    MoveL [[19.252,56.774,6.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.252,56.774,5.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.252,56.774,0.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.861,62.451,-3.653],[0.00000000,0.61791513,-0.78624480,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.320,64.537,-5.000],[0.00000000,0.61952807,-0.78497450,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.103,73.101,-5.000],[0.00000000,0.62612199,-0.77972512,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.236,82.988,-5.000],[0.00000000,0.63814879,-0.76991306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.257,92.114,-5.000],[0.00000000,0.65185409,-0.75834441,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.912,98.459,-5.000],[0.00000000,0.66045887,-0.75086223,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.165,100.480,-3.653],[0.00000000,0.66318187,-0.74845829,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,0.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,5.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,6.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.021,105.918,15.000],[0.00000000,0.66721661,-0.74486375,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_433()
    MoveL [[13.531,55.372,6.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.531,55.372,5.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.531,55.372,0.000],[0.00000000,0.61534596,-0.78825716,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[12.139,61.049,-3.653],[0.00000000,0.61791385,-0.78624581,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.599,63.135,-5.000],[0.00000000,0.61955006,-0.78495715,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.421,71.545,-5.000],[0.00000000,0.62611883,-0.77972765,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.605,81.257,-5.000],[0.00000000,0.63814411,-0.76991694,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.692,90.183,-5.000],[0.00000000,0.65184700,-0.75835050,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[2.823,92.535,-5.000],[0.00000000,0.65236099,-0.75790840,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.685,98.320,-1.146],[0.00000000,0.65362368,-0.75681972,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,0.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,5.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,6.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,100.057,15.000],[0.00000000,0.64809345,-0.76156082,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_434()
    MoveL [[0.100,95.542,6.000],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.542,5.000],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,95.542,0.000],[0.00000000,0.75724009,-0.65313662,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.866,93.134,-1.867],[0.00000000,0.76370526,-0.64556508,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.990,89.212,-5.000],[0.00000000,0.77083400,-0.63703607,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[5.791,88.207,-5.000],[0.00000000,0.77264732,-0.63483550,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_64, tBrush \WObj:=wCanvas;
    MoveL [[9.438,83.777,-5.000],[0.00000000,0.77827699,-0.62792112,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.808,79.842,-5.000],[0.00000000,0.78515935,-0.61929378,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.906,76.400,-5.000],[0.00000000,0.79375348,-0.60823961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[17.247,75.002,-5.000],[0.00000000,0.79739360,-0.60345957,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[18.739,73.446,-3.653],[0.00000000,0.80140800,-0.59811806,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,0.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,5.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,6.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.864,69.306,15.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_435()
    MoveL [[0.100,105.195,6.000],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,105.195,5.000],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,105.195,0.000],[0.00000000,0.75711784,-0.65327833,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.339,102.141,-2.367],[0.00000000,0.76148411,-0.64818357,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.919,98.810,-5.000],[0.00000000,0.76550930,-0.64342483,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.499,96.772,-5.000],[0.00000000,0.76795897,-0.64049904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.371,91.912,-5.000],[0.00000000,0.77264530,-0.63483796,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.951,87.563,-5.000],[0.00000000,0.77827331,-0.62792567,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.237,83.726,-5.000],[0.00000000,0.78515222,-0.61930283,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.226,80.405,-5.000],[0.00000000,0.79373850,-0.60825915,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[21.420,79.160,-5.000],[0.00000000,0.79715989,-0.60376826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[22.911,77.604,-3.653],[0.00000000,0.80139788,-0.59813162,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,0.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,5.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,6.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.037,73.464,15.000],[0.00000000,0.80428104,-0.59424911,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
ENDMODULE
