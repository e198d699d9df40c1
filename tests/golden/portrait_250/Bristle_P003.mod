MODULE Bristle_P003
  ! bristle painting program Bristle: module 4 of 6: part 3, strokes 285..430; loaded and run by Bristle:main
  ! Strokes: examples/portrait_250.csv
  ! Stroke file sha256: 415164db453818e6fc917f6274a0d377d1f6570b28c970d0e521e266a6aebb26
  ! Cell: paper cell: IRB 120, horizontal canvas, 5 greys (<default cell>)
  PROC Part003()
    ! stroke 285: source stroke 78, grey70
    IF nLastStroke < 285 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[249.900,165.847,15.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[20.4948,28.5184,27.2329,0.0000,34.2486,262.6407],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_285;
      nLastStroke := 285;
    ENDIF
    ! stroke 286: source stroke 78, grey70
    IF nLastStroke < 286 THEN
      IF bResume THEN
        ResumeAt [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[81.4976,48.8486,9.8497,0.0000,31.3017,224.5087],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey70;
      Wipe_grey70;
      MoveAbsJ [[21.3608,26.2984,30.6762,0.0000,33.0254,260.8009],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_286;
      nLastStroke := 286;
    ENDIF
    ! stroke 287: source stroke 78, grey70
    IF nLastStroke < 287 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[246.944,191.548,15.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[21.5709,24.4985,33.4171,0.0000,32.0844,261.2802],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        GoEntry [[46.306,97.946,15.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.0744,37.1989,13.1990,0.0000,39.6021,123.3478],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_297;
      nLastStroke := 297;
    ENDIF
    ! stroke 298: source stroke 64, grey30
    IF nLastStroke < 298 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
      MoveAbsJ [[-16.4782,42.5090,4.2479,0.0000,43.2431,65.2827],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_300;
      nLastStroke := 300;
    ENDIF
    ! stroke 301: source stroke 72, grey50
    IF nLastStroke < 301 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,87.675,15.000],[0.00000000,0.99761831,0.06897616,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.8524,40.8288,7.1056,0.0000,42.0655,65.2372],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_301;
      nLastStroke := 301;
    ENDIF
    ! stroke 302: source stroke 72, grey50
    IF nLastStroke < 302 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,97.570,15.000],[0.00000000,0.99697629,0.07770635,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.2425,39.1882,9.8739,0.0000,40.9379,63.8440],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_302;
      nLastStroke := 302;
    ENDIF
    ! stroke 303: source stroke 118, grey50
    IF nLastStroke < 303 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[17.990,83.425,15.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.4067,40.7017,7.3209,0.0000,41.9774,20.3236],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_303;
      nLastStroke := 303;
    ENDIF
    ! stroke 304: source stroke 118, grey50
    IF nLastStroke < 304 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[25.216,81.035,15.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-13.3964,40.8038,7.1481,0.0000,42.0482,21.3339],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-12.5525,40.0627,8.4011,0.0000,41.5362,22.1779],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_305;
      nLastStroke := 305;
    ENDIF
    ! stroke 306: source stroke 67, grey50
    IF nLastStroke < 306 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[18.920,143.888,15.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-16.5880,30.9141,23.4455,0.0000,35.6405,31.5493],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_306;
      nLastStroke := 306;
    ENDIF
    ! stroke 307: source stroke 67, grey50
    IF nLastStroke < 307 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[26.465,144.894,15.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.5084,30.4200,24.2325,0.0000,35.3476,32.6289],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-14.3786,30.7753,23.6668,0.0000,35.5579,33.7587],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_308;
      nLastStroke := 308;
    ENDIF
    ! stroke 309: source stroke 56, grey50
    IF nLastStroke < 309 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,60.521,15.000],[0.00000000,0.94181789,-0.33612358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.8652,45.5271,-0.9388,0.0000,45.4117,113.4166],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_309;
      nLastStroke := 309;
    ENDIF
    ! stroke 310: source stroke 56, grey50
    IF nLastStroke < 310 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,53.350,15.000],[0.00000000,0.94641518,-0.32295248,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.6230,46.8267,-3.1917,0.0000,46.3650,112.0602],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-15.3879,48.1563,-5.5079,0.0000,47.3517,112.2956],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[115.839,21.640,15.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-1.0971,49.6864,-8.1868,0.0000,48.5004,211.0128],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_315;
      nLastStroke := 315;
    ENDIF
    ! stroke 316: source stroke 92, grey50
    IF nLastStroke < 316 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[119.200,18.797,15.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.6906,50.2478,-9.1732,0.0000,48.9254,211.4194],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_316;
      nLastStroke := 316;
    ENDIF
    ! stroke 317: source stroke 92, grey50
    IF nLastStroke < 317 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[123.601,18.726,15.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-0.1666,50.2555,-9.1868,0.0000,48.9313,211.9434],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[15.8846,38.9746,10.2327,0.0000,40.7928,202.3935],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_318;
      nLastStroke := 318;
    ENDIF
    ! stroke 319: source stroke 90, grey50
    IF nLastStroke < 319 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[247.485,97.231,15.000],[0.00000000,0.66582367,-0.74610914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[16.9149,39.1220,9.9851,0.0000,40.8929,203.4239],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_319;
      nLastStroke := 319;
    ENDIF
    ! stroke 320: source stroke 90, grey50
    IF nLastStroke < 320 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,107.325,15.000],[0.00000000,0.65708298,-0.75381826,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[17.6445,37.6008,12.5302,0.0000,39.8691,205.4890],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[23.3406,21.8562,37.3518,0.0000,30.7920,160.0411],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_322;
      nLastStroke := 322;
    ENDIF
    ! stroke 323: source stroke 74, grey50
    IF nLastStroke < 323 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[249.900,203.264,15.000],[0.00000000,0.91627043,-0.40056024,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[22.8269,22.9355,35.7578,0.0000,31.3067,160.0533],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[11.3932,18.2717,42.5048,0.0000,29.2235,45.2048],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_336;
      nLastStroke := 336;
    ENDIF
    ! stroke 337: source stroke 81, grey70
    IF nLastStroke < 337 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[189.977,215.434,15.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[12.8623,18.0594,42.8028,0.0000,29.1378,46.6739],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_337;
      nLastStroke := 337;
    ENDIF
    ! stroke 338: source stroke 81, grey70
    IF nLastStroke < 338 THEN
      IF bResume THEN
        Redip_grey70;
        GoEntry [[197.241,213.161,15.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.1361,18.6995,41.9017,0.0000,29.3988,47.9477],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[14.5455,38.9354,10.2984,0.0000,40.7662,-36.9355],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_339;
      nLastStroke := 339;
    ENDIF
    ! stroke 340: source stroke 63, grey10
    IF nLastStroke < 340 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[232.708,86.293,15.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[14.5929,40.2481,8.0881,0.0000,41.6638,-36.8881],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_340;
      nLastStroke := 340;
    ENDIF
    ! stroke 341: source stroke 63, grey10
    IF nLastStroke < 341 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[229.846,79.240,15.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[13.9921,41.3201,6.2724,0.0000,42.4075,-37.4889],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[3.9115,29.3551,25.9184,0.0000,34.7265,-55.3128],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_342;
      nLastStroke := 342;
    ENDIF
    ! stroke 343: source stroke 83, grey10
    IF nLastStroke < 343 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[149.385,133.032,15.000],[0.00000000,0.26535161,0.96415171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.8017,30.2993,24.4243,0.0000,35.2765,-55.4226],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_343;
      nLastStroke := 343;
    ENDIF
    ! stroke 344: source stroke 112, grey10
    IF nLastStroke < 344 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,17.650,15.000],[0.00000000,0.49879034,0.86672268,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.5174,53.8214,-15.4921,0.0000,51.6707,-44.6774],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_344;
      nLastStroke := 344;
    ENDIF
    ! stroke 345: source stroke 112, grey10
    IF nLastStroke < 345 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,25.450,15.000],[0.00000000,0.54811937,0.83640012,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.7456,52.2030,-12.6221,0.0000,50.4191,-38.2695],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_345;
      nLastStroke := 345;
    ENDIF
    ! stroke 346: source stroke 112, grey10
    IF nLastStroke < 346 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,33.544,15.000],[0.00000000,0.53344450,0.84583507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.9901,50.5829,-9.7628,0.0000,49.1799,-40.5131],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-10.4318,49.2317,-7.3894,0.0000,48.1576,16.8883],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_347;
      nLastStroke := 347;
    ENDIF
    ! stroke 348: source stroke 119, grey30
    IF nLastStroke < 348 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[42.370,29.152,15.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.9536,49.6055,-8.0449,0.0000,48.4394,17.3664],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_348;
      nLastStroke := 348;
    ENDIF
    ! stroke 349: source stroke 119, grey30
    IF nLastStroke < 349 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[46.761,29.448,15.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-9.4402,49.3997,-7.6838,0.0000,48.2841,17.8798],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_349;
      nLastStroke := 349;
    ENDIF
    ! stroke 350: source stroke 146, grey30
    IF nLastStroke < 350 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[0.100,101.259,15.000],[0.00000000,0.71461108,0.69952199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.3924,38.5847,10.8865,0.0000,40.5289,-16.1697],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_350;
      nLastStroke := 350;
    ENDIF
    ! stroke 351: source stroke 146, grey30
    IF nLastStroke < 351 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[0.100,114.245,15.000],[0.00000000,0.71903810,0.69497066,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-17.9409,36.4906,14.3740,0.0000,39.1354,-15.9907],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_351;
      nLastStroke := 351;
    ENDIF
    ! stroke 352: source stroke 86, grey30
    IF nLastStroke < 352 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[34.526,67.208,15.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.8074,42.8342,3.6922,0.0000,43.4736,-57.3481],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_352;
      nLastStroke := 352;
    ENDIF
    ! stroke 353: source stroke 86, grey30
    IF nLastStroke < 353 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-12.1771,43.4363,2.6613,0.0000,43.9024,-57.7177],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_353;
      nLastStroke := 353;
    ENDIF
    ! stroke 354: source stroke 86, grey30
    IF nLastStroke < 354 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[30.020,60.248,15.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-12.1878,44.2366,1.2870,0.0000,44.4764,-57.7284],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_354;
      nLastStroke := 354;
    ENDIF
    ! stroke 355: source stroke 122, grey30
    IF nLastStroke < 355 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[173.634,66.703,15.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.4042,41.7421,5.5550,0.0000,42.7029,-88.1565],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_355;
      nLastStroke := 355;
    ENDIF
    ! stroke 356: source stroke 122, grey30
    IF nLastStroke < 356 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[173.361,62.310,15.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.3052,42.5130,4.2411,0.0000,43.2459,-88.2555],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_356;
      nLastStroke := 356;
    ENDIF
    ! stroke 357: source stroke 122, grey30
    IF nLastStroke < 357 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[175.933,58.738,15.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[6.5842,43.2018,3.0632,0.0000,43.7350,-87.9765],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[1.8549,25.7263,31.5525,0.0000,32.7212,10.9412],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_362;
      nLastStroke := 362;
    ENDIF
    ! stroke 363: source stroke 76, grey50
    IF nLastStroke < 363 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[150.594,115.137,15.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[3.8047,33.2174,19.7394,0.0000,37.0432,45.8826],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_363;
      nLastStroke := 363;
    ENDIF
    ! stroke 364: source stroke 76, grey50
    IF nLastStroke < 364 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[143.733,118.431,15.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[2.8106,32.6144,20.7154,0.0000,36.6702,44.8885],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[1.6938,32.8603,20.3179,0.0000,36.8218,43.7717],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[31.706,29.162,15.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-11.2076,49.9963,-8.7311,0.0000,48.7348,30.6845],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_371;
      nLastStroke := 371;
    ENDIF
    ! stroke 372: source stroke 126, grey50
    IF nLastStroke < 372 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[38.579,25.890,15.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.3305,50.3865,-9.4172,0.0000,49.0307,31.5616],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-9.4996,49.7682,-8.3305,0.0000,48.5623,32.3926],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_373;
      nLastStroke := 373;
    ENDIF
    ! stroke 374: source stroke 52, grey50
    IF nLastStroke < 374 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[69.342,94.633,15.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-7.8179,37.1125,13.3426,0.0000,39.5449,-9.1251],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_374;
      nLastStroke := 374;
    ENDIF
    ! stroke 375: source stroke 52, grey50
    IF nLastStroke < 375 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[65.630,92.269,15.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.2847,37.5958,12.5384,0.0000,39.8658,-9.5918],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_375;
      nLastStroke := 375;
    ENDIF
    ! stroke 376: source stroke 52, grey50
    IF nLastStroke < 376 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[61.259,92.790,15.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-8.8963,37.6190,12.4997,0.0000,39.8812,-10.2035],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-16.7813,24.0691,34.0638,0.0000,31.8671,3.9296],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_377;
      nLastStroke := 377;
    ENDIF
    ! stroke 378: source stroke 80, grey50
    IF nLastStroke < 378 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[37.600,184.436,15.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.4809,23.8182,34.4405,0.0000,31.7413,5.2300],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_378;
      nLastStroke := 378;
    ENDIF
    ! stroke 379: source stroke 80, grey50
    IF nLastStroke < 379 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[43.833,188.804,15.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.6183,22.8803,35.8398,0.0000,31.2799,6.0926],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_379;
      nLastStroke := 379;
    ENDIF
    ! stroke 380: source stroke 205, grey50
    IF nLastStroke < 380 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[21.071,118.435,15.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.2363,34.8237,17.1201,0.0000,38.0562,23.1011],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_380;
      nLastStroke := 380;
    ENDIF
    ! stroke 381: source stroke 205, grey50
    IF nLastStroke < 381 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[26.863,117.359,15.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.3847,34.7508,17.2396,0.0000,38.0096,23.9527],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_381;
      nLastStroke := 381;
    ENDIF
    ! stroke 382: source stroke 102, grey50
    IF nLastStroke < 382 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,63.633,15.000],[0.00000000,0.91901814,-0.39421525,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.9726,44.9716,0.0208,0.0000,45.0077,120.4615],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-15.8013,45.8634,-1.5208,0.0000,45.6574,121.7101],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_383;
      nLastStroke := 383;
    ENDIF
    ! stroke 384: source stroke 102, grey50
    IF nLastStroke < 384 THEN
      IF bResume THEN
        Redip_grey50;
        GoEntry [[0.100,53.266,15.000],[0.00000000,0.87040015,-0.49234498,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.6202,46.8422,-3.2186,0.0000,46.3765,133.3695],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[-14.4550,44.9643,0.0333,0.0000,45.0024,173.9510],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_385;
      nLastStroke := 385;
    ENDIF
    ! stroke 386: source stroke 188, grey30
    IF nLastStroke < 386 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[6.155,58.559,15.000],[0.00000000,0.65338112,-0.75702913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-15.0680,45.5786,-1.0279,0.0000,45.4493,173.3380],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_386;
      nLastStroke := 386;
    ENDIF
    ! stroke 387: source stroke 248, grey30
    IF nLastStroke < 387 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[29.677,0.100,15.000],[0.00000000,0.63013072,-0.77648907,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.7958,56.2155,-19.7612,0.0000,53.5458,181.0847],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_387;
      nLastStroke := 387;
    ENDIF
    ! stroke 388: source stroke 248, grey30
    IF nLastStroke < 388 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[35.786,0.100,15.000],[0.00000000,0.64358180,-0.76537734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-10.1187,55.9594,-19.3033,0.0000,53.3439,179.7625],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_388;
      nLastStroke := 388;
    ENDIF
    ! stroke 389: source stroke 165, grey30
    IF nLastStroke < 389 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[5.233,34.163,15.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.4185,50.1970,-9.0840,0.0000,48.8869,120.5475],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_389;
      nLastStroke := 389;
    ENDIF
    ! stroke 390: source stroke 165, grey30
    IF nLastStroke < 390 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[3.496,28.534,15.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-14.4515,51.4009,-11.2046,0.0000,49.8038,120.5145],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_390;
      nLastStroke := 390;
    ENDIF
    ! stroke 391: source stroke 94, grey30
    IF nLastStroke < 391 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[0.1521,53.0571,-14.1351,0.0000,51.0780,201.0135],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_391;
      nLastStroke := 391;
    ENDIF
    ! stroke 392: source stroke 94, grey30
    IF nLastStroke < 392 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[130.164,3.141,15.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[0.5955,53.5226,-14.9612,0.0000,51.4386,201.4569],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_392;
      nLastStroke := 392;
    ENDIF
    ! stroke 393: source stroke 94, grey30
    IF nLastStroke < 393 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[134.495,3.930,15.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.0965,53.3657,-14.6826,0.0000,51.3169,201.9579],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_393;
      nLastStroke := 393;
    ENDIF
    ! stroke 394: source stroke 85, grey30
    IF nLastStroke < 394 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.252,108.353,15.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.0608,34.2038,18.1343,0.0000,37.6620,277.8119],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_394;
      nLastStroke := 394;
    ENDIF
    ! stroke 395: source stroke 85, grey30
    IF nLastStroke < 395 THEN
      IF bResume THEN
        ResumeAt [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]];
      ELSE
        MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[60.4988,48.8385,9.8693,0.0000,31.2922,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey30;
      Wipe_grey30;
      MoveAbsJ [[60.4988,35.9472,9.6060,0.0000,44.4468,215.7873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
      MoveAbsJ [[1.3136,34.8721,17.0408,0.0000,38.0871,278.0646],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_395;
      nLastStroke := 395;
    ENDIF
    ! stroke 396: source stroke 85, grey30
    IF nLastStroke < 396 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[132.943,100.092,15.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[1.1379,35.5744,15.8869,0.0000,38.5387,277.8890],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_396;
      nLastStroke := 396;
    ENDIF
    ! stroke 397: source stroke 113, grey30
    IF nLastStroke < 397 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[28.340,214.803,15.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-18.7228,19.5700,40.6643,0.0000,29.7658,126.5860],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_397;
      nLastStroke := 397;
    ENDIF
    ! stroke 398: source stroke 113, grey30
    IF nLastStroke < 398 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[32.276,216.772,15.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-18.1275,19.0627,41.3870,0.0000,29.5503,127.1813],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_398;
      nLastStroke := 398;
    ENDIF
    ! stroke 399: source stroke 113, grey30
    IF nLastStroke < 399 THEN
      IF bResume THEN
        Redip_grey30;
        GoEntry [[34.075,220.789,15.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-18.0378,18.3469,42.3990,0.0000,29.2541,127.2710],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
      MoveAbsJ [[-23.5173,14.8827,47.1611,0.0000,27.9563,203.8841],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      Stroke_400;
      nLastStroke := 400;
    ENDIF
    ! stroke 401: source stroke 147, grey10
    IF nLastStroke < 401 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[9.967,249.900,15.000],[0.00000000,0.36497999,-0.93101536,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-24.7000,15.3075,46.5895,0.0000,28.1029,202.4873],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        GoEntry [[3.591,249.900,15.000],[0.00000000,0.62244176,-0.78266612,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-25.8938,15.7631,45.9727,0.0000,28.2641,167.1168],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_403;
      nLastStroke := 403;
    ENDIF
    ! stroke 404: source stroke 75, grey10
    IF nLastStroke < 404 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,179.033,15.000],[0.00000000,0.64043767,-0.76801015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-21.2628,26.5400,30.3047,0.0000,33.1553,169.0882],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Stroke_404;
      nLastStroke := 404;
    ENDIF
    ! stroke 405: source stroke 75, grey10
    IF nLastStroke < 405 THEN
      IF bResume THEN
        Redip_grey10;
        GoEntry [[0.100,194.300,15.000],[0.00000000,0.63874077,-0.76942201,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], 25.000;
      ELSE
        MoveAbsJ [[-22.2235,24.2656,33.7682,0.0000,31.9662,168.3806],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
        MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
        MoveAbsJ [[49.9936,48.8446,9.8575,0.0000,31.2979,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, fine, tBrush;
      ENDIF
      Dip_grey10;
      Wipe_grey10;
      MoveAbsJ [[49.9936,35.9545,9.5942,0.0000,44.4513,31.9173],[9E9,9E9,9E9,9E9,9E9,9E9]], vTravelJoint, z20, tBrush;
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
  ENDPROC
  PROC Stroke_285()
    MoveL [[249.900,165.847,6.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,165.847,5.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,165.847,0.000],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.754,165.549,-0.208],[0.00000000,0.24068579,-0.97060309,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.681,165.399,-0.312],[0.00000000,0.21917489,-0.97568559,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.608,165.250,-0.415],[0.00000000,0.19755692,-0.98029142,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.510,165.116,-0.519],[0.00000000,0.17584242,-0.98441833,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[249.412,164.982,-0.623],[0.00000000,0.15404202,-0.98806430,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[247.529,162.409,-2.616],[0.00000000,0.14132439,-0.98996334,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[245.315,159.689,-4.808],[0.00000000,0.11570681,-0.99328341,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[245.108,159.461,-5.000],[0.00000000,0.11343631,-0.99354527,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_18, tBrush \WObj:=wCanvas;
    MoveL [[242.968,157.093,-5.000],[0.00000000,0.08985132,-0.99595519,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.490,154.624,-5.000],[0.00000000,0.06391302,-0.99795547,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.882,152.283,-5.000],[0.00000000,0.03804914,-0.99927587,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.149,150.073,-5.000],[0.00000000,0.01241365,-0.99992295,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.291,147.993,-5.000],[0.00000000,0.01284786,0.99991746,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.312,146.046,-5.000],[0.00000000,0.03760253,0.99929277,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.215,144.231,-5.000],[0.00000000,0.06173374,0.99809265,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.001,142.549,-5.000],[0.00000000,0.07943713,0.99683988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[222.320,142.212,-5.000],[0.00000000,0.07994065,0.99679963,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,0.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,6.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[215.148,138.668,15.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_286()
    MoveL [[249.900,180.650,6.000],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,180.650,5.000],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,180.650,0.000],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.251,179.147,-1.024],[0.00000000,0.26353600,-0.96464956,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[248.605,177.651,-2.042],[0.00000000,0.24540549,-0.96942052,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[247.849,176.209,-3.060],[0.00000000,0.22718873,-0.97385075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[247.093,174.766,-4.078],[0.00000000,0.21534409,-0.97653823,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[246.345,173.493,-5.000],[0.00000000,0.20431046,-0.97890614,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[245.463,171.994,-5.000],[0.00000000,0.19127361,-0.98153676,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[243.717,169.335,-5.000],[0.00000000,0.16656169,-0.98603104,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.854,166.789,-5.000],[0.00000000,0.14132823,-0.98996279,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.875,164.357,-5.000],[0.00000000,0.11570894,-0.99328316,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.778,162.038,-5.000],[0.00000000,0.08985162,-0.99595516,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.564,159.832,-5.000],[0.00000000,0.06391146,-0.99795557,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.233,157.739,-5.000],[0.00000000,0.03804579,-0.99927600,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.785,155.760,-5.000],[0.00000000,0.01240869,-0.99992301,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.221,153.894,-5.000],[0.00000000,0.01285417,0.99991738,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.539,152.141,-5.000],[0.00000000,0.03760991,0.99929250,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.740,150.501,-5.000],[0.00000000,0.06174187,0.99809215,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.825,148.975,-5.000],[0.00000000,0.07944134,0.99683954,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.850,147.505,-5.000],[0.00000000,0.08114363,0.99670242,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,0.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,6.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[209.678,143.960,15.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_287()
    MoveL [[246.944,191.548,6.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.944,191.548,5.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[246.944,191.548,0.000],[0.00000000,0.26126897,-0.96526604,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.737,184.219,-5.000],[0.00000000,0.25618702,-0.96662723,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[243.433,183.523,-5.000],[0.00000000,0.25570451,-0.96675499,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[242.178,180.827,-5.000],[0.00000000,0.23868165,-0.97109787,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[240.826,178.246,-5.000],[0.00000000,0.21535337,-0.97653619,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.375,175.777,-5.000],[0.00000000,0.19128181,-0.98153516,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.827,173.420,-5.000],[0.00000000,0.16656841,-0.98602990,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.180,171.170,-5.000],[0.00000000,0.14133308,-0.98996210,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.434,169.025,-5.000],[0.00000000,0.11571164,-0.99328285,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[232.587,166.982,-5.000],[0.00000000,0.08985199,-0.99595513,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.638,165.040,-5.000],[0.00000000,0.06390947,-0.99795570,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.584,163.195,-5.000],[0.00000000,0.03804156,-0.99927616,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.422,161.447,-5.000],[0.00000000,0.01240245,-0.99992309,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.150,159.794,-5.000],[0.00000000,0.01286208,0.99991728,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.766,158.236,-5.000],[0.00000000,0.03761910,0.99929215,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.266,156.771,-5.000],[0.00000000,0.06175190,0.99809153,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.649,155.401,-5.000],[0.00000000,0.07944651,0.99683913,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.969,155.065,-5.000],[0.00000000,0.07994922,0.99679894,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,0.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,5.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,6.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.797,151.521,15.000],[0.00000000,0.08524667,0.99635988,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[46.306,97.946,6.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.306,97.946,5.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.306,97.946,0.000],[0.00000000,0.92579738,-0.37802012,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[38.391,99.107,-5.000],[0.00000000,0.92435867,-0.38152464,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[37.640,99.217,-5.000],[0.00000000,0.92422149,-0.38185684,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[30.441,100.395,-5.000],[0.00000000,0.91904745,-0.39414692,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.813,101.732,-5.000],[0.00000000,0.91108405,-0.41222064,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.760,103.221,-5.000],[0.00000000,0.90284273,-0.42997093,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.953,104.020,-5.000],[0.00000000,0.89602732,-0.44399891,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.291,104.854,-5.000],[0.00000000,0.88985795,-0.45623768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.777,105.721,-5.000],[0.00000000,0.88300176,-0.46936968,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.412,106.619,-5.000],[0.00000000,0.87536317,-0.48346595,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[7.351,106.644,-5.000],[0.00000000,0.87513204,-0.48388419,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_03, tBrush \WObj:=wCanvas;
    MoveL [[5.195,107.546,-3.540],[0.00000000,0.86683316,-0.49859832,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.128,108.500,-2.117],[0.00000000,0.85819624,-0.51332174,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,0.000],[0.00000000,0.85404437,-0.52020017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,5.000],[0.00000000,0.85404437,-0.52020017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,6.000],[0.00000000,0.85404437,-0.52020017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,110.017,15.000],[0.00000000,0.85404437,-0.52020017,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[0.100,77.754,6.000],[0.00000000,0.99741635,0.07183755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,77.754,5.000],[0.00000000,0.99741635,0.07183755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,77.754,0.000],[0.00000000,0.99741635,0.07183755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.956,82.496,-4.242],[0.00000000,0.99764325,0.06861453,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[5.835,83.332,-5.000],[0.00000000,0.99768393,0.06802046,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_72, tBrush \WObj:=wCanvas;
    MoveL [[11.927,89.129,-5.000],[0.00000000,0.99795610,0.06390324,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.539,95.346,-5.000],[0.00000000,0.99815363,0.06073979,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.791,101.146,-5.000],[0.00000000,0.99836492,0.05716202,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.683,106.529,-5.000],[0.00000000,0.99859009,0.05308325,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.213,111.493,-5.000],[0.00000000,0.99876443,0.04969517,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.780,111.997,-5.000],[0.00000000,0.99876965,0.04959022,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,0.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,5.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,6.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.759,117.312,15.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_301()
    MoveL [[0.100,87.675,6.000],[0.00000000,0.99761831,0.06897616,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,87.675,5.000],[0.00000000,0.99761831,0.06897616,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,87.675,0.000],[0.00000000,0.99761831,0.06897616,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[5.856,93.231,-5.000],[0.00000000,0.99780370,0.06624028,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[7.001,94.336,-5.000],[0.00000000,0.99783968,0.06569609,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[13.646,100.584,-5.000],[0.00000000,0.99815365,0.06073950,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.936,106.419,-5.000],[0.00000000,0.99836494,0.05716160,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.871,111.841,-5.000],[0.00000000,0.99859012,0.05308262,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.450,116.850,-5.000],[0.00000000,0.99876445,0.04969479,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.930,119.055,-5.000],[0.00000000,0.99878205,0.04933981,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,0.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,5.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,6.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[39.909,124.370,15.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_302()
    MoveL [[0.100,97.570,6.000],[0.00000000,0.99697629,0.07770635,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,97.570,5.000],[0.00000000,0.99697629,0.07770635,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,97.570,0.000],[0.00000000,0.99697629,0.07770635,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.074,99.544,-1.745],[0.00000000,0.99754258,0.07006277,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.869,103.111,-5.000],[0.00000000,0.99790048,0.06476596,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.753,105.823,-5.000],[0.00000000,0.99815367,0.06073922,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.080,111.693,-5.000],[0.00000000,0.99836496,0.05716118,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.058,117.154,-5.000],[0.00000000,0.99859016,0.05308200,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.687,122.207,-5.000],[0.00000000,0.99876447,0.04969441,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.255,122.712,-5.000],[0.00000000,0.99876968,0.04958953,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,0.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,5.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,6.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.234,128.027,15.000],[0.00000000,0.99882396,0.04848397,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_303()
    MoveL [[17.990,83.425,6.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.990,83.425,5.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.990,83.425,0.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.878,88.191,-2.980],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.802,91.423,-5.000],[0.00000000,0.89280839,0.45043666,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.784,92.181,-5.000],[0.00000000,0.89439609,0.44727579,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.987,96.168,-5.000],[0.00000000,0.89212159,0.45179539,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.190,100.154,-5.000],[0.00000000,0.88202393,0.47120462,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.390,103.782,-5.000],[0.00000000,0.87186044,0.48975440,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.590,107.410,-5.000],[0.00000000,0.86157228,0.50763491,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.788,110.680,-5.000],[0.00000000,0.85129849,0.52468170,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.985,113.950,-5.000],[0.00000000,0.84089595,0.54119683,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.180,116.862,-5.000],[0.00000000,0.83057313,0.55690957,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.375,119.773,-5.000],[0.00000000,0.82011759,0.57219502,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.539,121.954,-5.000],[0.00000000,0.81118030,0.58479614,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[19.569,122.355,-4.749],[0.00000000,0.80952503,0.58708537,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[19.664,123.617,-3.957],[0.00000000,0.79450631,0.60725589,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.759,124.880,-3.166],[0.00000000,0.77901252,0.62700837,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.700,126.145,-2.374],[0.00000000,0.76934777,0.63883018,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.640,127.410,-1.583],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,0.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,5.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,6.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[19.521,129.940,15.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_304()
    MoveL [[25.216,81.035,6.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.216,81.035,5.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.216,81.035,0.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.028,89.033,-5.000],[0.00000000,0.88580679,0.46405424,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.950,92.350,-5.000],[0.00000000,0.88575912,0.46414522,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.851,96.339,-5.000],[0.00000000,0.87424971,0.48547652,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.751,100.328,-5.000],[0.00000000,0.86258917,0.50590505,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.649,103.958,-5.000],[0.00000000,0.85060672,0.52580244,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.547,107.589,-5.000],[0.00000000,0.83845028,0.54497811,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.442,110.861,-5.000],[0.00000000,0.82599715,0.56367430,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.337,114.134,-5.000],[0.00000000,0.81335130,0.58177286,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.229,117.048,-5.000],[0.00000000,0.80033230,0.59955668,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.121,119.963,-5.000],[0.00000000,0.78709790,0.61682810,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[24.042,121.792,-5.000],[0.00000000,0.77754925,0.62882205,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[23.963,123.622,-5.000],[0.00000000,0.76788622,0.64058626,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[23.900,125.075,-4.091],[0.00000000,0.76012589,0.64977583,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,0.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,5.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,6.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.592,131.613,15.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_305()
    MoveL [[32.322,83.762,6.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.322,83.762,5.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.322,83.762,0.000],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.211,88.508,-2.967],[0.00000000,0.88592167,0.46383487,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.134,91.760,-5.000],[0.00000000,0.87859102,0.47757494,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.116,92.519,-5.000],[0.00000000,0.87684964,0.48076471,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[31.915,94.514,-5.000],[0.00000000,0.86629558,0.49953175,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.714,96.510,-5.000],[0.00000000,0.85544039,0.51790128,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.312,100.501,-5.000],[0.00000000,0.84190912,0.53961934,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.908,104.134,-5.000],[0.00000000,0.82800888,0.56071499,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.503,107.768,-5.000],[0.00000000,0.81388389,0.58102755,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.095,111.043,-5.000],[0.00000000,0.79912564,0.60116405,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.688,114.318,-5.000],[0.00000000,0.78410837,0.62062393,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.277,117.235,-5.000],[0.00000000,0.76823040,0.64017346,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.867,120.152,-5.000],[0.00000000,0.75205040,0.65910560,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.509,122.373,-5.000],[0.00000000,0.73750849,0.67533786,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[28.444,122.770,-4.749],[0.00000000,0.73488261,0.67819433,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[28.041,125.270,-3.166],[0.00000000,0.74081643,0.67170754,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[27.981,126.535,-2.374],[0.00000000,0.75023496,0.66117132,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[27.922,127.800,-1.583],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,0.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,5.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,6.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.803,130.329,15.000],[0.00000000,0.75950365,0.65050305,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_306()
    MoveL [[18.920,143.888,6.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.920,143.888,5.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.920,143.888,0.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[17.248,136.065,-5.000],[0.00000000,0.93271501,0.36061436,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.090,135.323,-5.000],[0.00000000,0.93259160,0.36093339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[15.939,129.485,-5.000],[0.00000000,0.92875821,0.37068611,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.821,122.917,-5.000],[0.00000000,0.92436115,0.38151862,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.732,115.605,-5.000],[0.00000000,0.92075945,0.39013079,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.668,107.540,-5.000],[0.00000000,0.91775891,0.39713799,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.627,98.717,-5.000],[0.00000000,0.91522266,0.40294848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.609,89.131,-5.000],[0.00000000,0.91305187,0.40784345,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.612,78.781,-5.000],[0.00000000,0.91159408,0.41109152,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[9.542,78.025,-5.000],[0.00000000,0.91155495,0.41117828,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,0.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,5.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,6.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.811,70.058,15.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_307()
    MoveL [[26.465,144.894,6.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.465,144.894,5.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.465,144.894,0.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.793,137.070,-5.000],[0.00000000,0.93300647,0.35985960,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.100,133.825,-5.000],[0.00000000,0.93258844,0.36094156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.990,128.196,-5.000],[0.00000000,0.92875339,0.37069817,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.901,121.792,-5.000],[0.00000000,0.92435871,0.38152454,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.831,114.611,-5.000],[0.00000000,0.92075813,0.39013391,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.781,106.653,-5.000],[0.00000000,0.91775815,0.39713974,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.751,97.920,-5.000],[0.00000000,0.91522221,0.40294951,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.740,88.411,-5.000],[0.00000000,0.91305159,0.40784408,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.750,78.125,-5.000],[0.00000000,0.91159397,0.41109176,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.446,74.821,-5.000],[0.00000000,0.91146157,0.41138523,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,0.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,5.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,6.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[15.715,66.854,15.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_308()
    MoveL [[32.940,140.893,6.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.940,140.893,5.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.940,140.893,0.000],[0.00000000,0.93400912,0.35724915,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.269,133.070,-5.000],[0.00000000,0.93270901,0.36062987,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[31.110,132.327,-5.000],[0.00000000,0.93258503,0.36095036,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[30.042,126.908,-5.000],[0.00000000,0.92874825,0.37071106,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.980,120.666,-5.000],[0.00000000,0.92435615,0.38153074,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.930,113.616,-5.000],[0.00000000,0.92075676,0.39013714,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.894,105.767,-5.000],[0.00000000,0.91775738,0.39714153,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.875,97.123,-5.000],[0.00000000,0.91522175,0.40295056,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.872,87.690,-5.000],[0.00000000,0.91305130,0.40784472,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.888,77.469,-5.000],[0.00000000,0.91159386,0.41109201,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[23.819,76.713,-5.000],[0.00000000,0.91155474,0.41117873,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,0.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,5.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,6.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.087,68.747,15.000],[0.00000000,0.91114199,0.41209255,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_309()
    MoveL [[0.100,60.521,6.000],[0.00000000,0.94181789,-0.33612358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,60.521,5.000],[0.00000000,0.94181789,-0.33612358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,60.521,0.000],[0.00000000,0.94181789,-0.33612358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.191,60.516,-0.057],[0.00000000,0.94416430,-0.32947500,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[8.097,60.297,-5.000],[0.00000000,0.94594940,-0.32431424,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[9.503,60.258,-5.000],[0.00000000,0.94626396,-0.32339530,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[18.209,59.995,-5.000],[0.00000000,0.94583299,-0.32465361,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.308,59.727,-5.000],[0.00000000,0.94533215,-0.32610909,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.801,59.455,-5.000],[0.00000000,0.94474295,-0.32781208,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.690,59.178,-5.000],[0.00000000,0.94403975,-0.32983170,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.976,58.895,-5.000],[0.00000000,0.94318592,-0.33226543,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.661,58.608,-5.000],[0.00000000,0.94243827,-0.33438018,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[53.419,58.567,-5.000],[0.00000000,0.94241428,-0.33444779,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,0.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,5.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,6.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.407,58.136,15.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_310()
    MoveL [[0.100,53.350,6.000],[0.00000000,0.94641518,-0.32295248,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.350,5.000],[0.00000000,0.94641518,-0.32295248,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.350,0.000],[0.00000000,0.94641518,-0.32295248,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.097,53.126,-5.000],[0.00000000,0.94626254,-0.32339946,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[9.296,53.092,-5.000],[0.00000000,0.94623963,-0.32346648,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[17.983,52.830,-5.000],[0.00000000,0.94583301,-0.32465354,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.060,52.563,-5.000],[0.00000000,0.94533218,-0.32610899,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.528,52.292,-5.000],[0.00000000,0.94474300,-0.32781193,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.386,52.016,-5.000],[0.00000000,0.94403985,-0.32983143,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.635,51.735,-5.000],[0.00000000,0.94318610,-0.33226494,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.275,51.450,-5.000],[0.00000000,0.94243839,-0.33437986,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.588,51.271,-5.000],[0.00000000,0.94235716,-0.33460871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,0.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,5.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,6.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.577,50.841,15.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_311()
    MoveL [[0.100,46.179,6.000],[0.00000000,0.94641407,-0.32295573,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,46.179,5.000],[0.00000000,0.94641407,-0.32295573,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,46.179,0.000],[0.00000000,0.94641407,-0.32295573,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.097,45.955,-5.000],[0.00000000,0.94625841,-0.32341154,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.089,45.927,-5.000],[0.00000000,0.94623908,-0.32346808,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[17.757,45.666,-5.000],[0.00000000,0.94583303,-0.32465348,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.812,45.399,-5.000],[0.00000000,0.94533221,-0.32610889,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.254,45.129,-5.000],[0.00000000,0.94474306,-0.32781177,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.082,44.854,-5.000],[0.00000000,0.94403994,-0.32983115,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.294,44.575,-5.000],[0.00000000,0.94318627,-0.33226444,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.889,44.292,-5.000],[0.00000000,0.94243850,-0.33437954,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[52.647,44.251,-5.000],[0.00000000,0.94241449,-0.33444721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,0.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,5.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,6.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[60.635,43.821,15.000],[0.00000000,0.94216110,-0.33516036,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[115.839,21.640,6.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.839,21.640,5.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[115.839,21.640,0.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[117.619,26.382,-3.166],[0.00000000,0.49477176,-0.86902296,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.513,29.177,-5.000],[0.00000000,0.48637220,-0.87375173,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[120.653,35.867,-5.000],[0.00000000,0.46584856,-0.88486447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.195,40.358,-5.000],[0.00000000,0.44271126,-0.89666423,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[122.966,42.603,-5.000],[0.00000000,0.43093717,-0.90238193,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[123.737,44.848,-5.000],[0.00000000,0.41902017,-0.90797693,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.521,46.969,-5.000],[0.00000000,0.40665398,-0.91358226,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.306,49.090,-5.000],[0.00000000,0.39413101,-0.91905427,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.091,51.211,-5.000],[0.00000000,0.38144554,-0.92439131,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.875,53.332,-5.000],[0.00000000,0.36859136,-0.92959153,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.675,55.330,-5.000],[0.00000000,0.35520001,-0.93479033,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.475,57.327,-5.000],[0.00000000,0.34162179,-0.93983751,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.275,59.325,-5.000],[0.00000000,0.32784867,-0.94473025,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.075,61.323,-5.000],[0.00000000,0.31387177,-0.94946538,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.892,63.200,-5.000],[0.00000000,0.29948174,-0.95410203,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.710,65.076,-5.000],[0.00000000,0.28486528,-0.95856756,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.527,66.953,-5.000],[0.00000000,0.26250441,-0.96493079,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.344,68.829,-5.000],[0.00000000,0.23981335,-0.97081901,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.710,69.494,-5.000],[0.00000000,0.23566561,-0.97183420,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[135.317,72.416,-2.916],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,0.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,5.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,6.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[137.565,76.504,15.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_316()
    MoveL [[119.200,18.797,6.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.200,18.797,5.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[119.200,18.797,0.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[121.500,24.925,-4.091],[0.00000000,0.48151849,-0.87643593,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[122.026,26.281,-5.000],[0.00000000,0.47520944,-0.87987271,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[123.543,30.189,-5.000],[0.00000000,0.45681913,-0.88955960,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.060,34.096,-5.000],[0.00000000,0.43809887,-0.89892679,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.958,36.253,-5.000],[0.00000000,0.42607075,-0.90468985,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.856,38.411,-5.000],[0.00000000,0.41390804,-0.91031870,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.754,40.569,-5.000],[0.00000000,0.40160672,-0.91581223,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.653,42.726,-5.000],[0.00000000,0.38916242,-0.92116915,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.559,44.749,-5.000],[0.00000000,0.37623926,-0.92652254,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.465,46.771,-5.000],[0.00000000,0.36315953,-0.93172697,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.371,48.794,-5.000],[0.00000000,0.34991776,-0.93678042,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.278,50.816,-5.000],[0.00000000,0.33650798,-0.94168061,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.192,52.704,-5.000],[0.00000000,0.32253148,-0.94655874,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.106,54.591,-5.000],[0.00000000,0.30836936,-0.95126670,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.021,56.478,-5.000],[0.00000000,0.29401389,-0.95580115,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.935,58.366,-5.000],[0.00000000,0.27945654,-0.96015834,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[136.858,60.118,-5.000],[0.00000000,0.26538952,-0.96414128,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[137.780,61.870,-5.000],[0.00000000,0.25110624,-0.96795953,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[138.703,63.623,-5.000],[0.00000000,0.23659451,-0.97160848,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[139.625,65.375,-5.000],[0.00000000,0.22184066,-0.97508293,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[141.224,68.283,-5.000],[0.00000000,0.22053717,-0.97537857,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,0.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,5.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,6.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.079,75.292,15.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_317()
    MoveL [[123.601,18.726,6.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.601,18.726,5.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.601,18.726,0.000],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[124.491,21.097,-1.583],[0.00000000,0.48397021,-0.87508447,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.381,23.468,-3.166],[0.00000000,0.46787276,-0.88379583,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[125.911,24.618,-3.957],[0.00000000,0.45517769,-0.89040062,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[126.442,25.768,-4.749],[0.00000000,0.44237913,-0.89682814,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[126.610,26.133,-5.000],[0.00000000,0.44055834,-0.89772398,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[128.039,29.229,-5.000],[0.00000000,0.42500411,-0.90519142,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.467,32.325,-5.000],[0.00000000,0.40923016,-0.91243119,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.493,34.395,-5.000],[0.00000000,0.39660494,-0.91798939,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.518,36.465,-5.000],[0.00000000,0.38384462,-0.92339770,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.543,38.534,-5.000],[0.00000000,0.37094541,-0.92865468,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.569,40.604,-5.000],[0.00000000,0.35790316,-0.93375871,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.596,42.528,-5.000],[0.00000000,0.34432664,-0.93884992,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.624,44.452,-5.000],[0.00000000,0.33059370,-0.94377317,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.652,46.377,-5.000],[0.00000000,0.31669920,-0.94852602,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.680,48.301,-5.000],[0.00000000,0.30263749,-0.95310574,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.708,50.078,-5.000],[0.00000000,0.28794333,-0.95764745,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.737,51.855,-5.000],[0.00000000,0.27306482,-0.96199564,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.766,53.632,-5.000],[0.00000000,0.25799468,-0.96614634,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.795,55.409,-5.000],[0.00000000,0.24272486,-0.97009517,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[142.823,57.037,-5.000],[0.00000000,0.22699503,-0.97389592,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[143.850,58.665,-5.000],[0.00000000,0.21104465,-0.97747642,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[145.906,61.921,-5.000],[0.00000000,0.20264912,-0.97925142,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[146.272,62.586,-5.000],[0.00000000,0.20555899,-0.97864473,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.762,65.295,-3.068],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,0.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,5.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,6.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.127,69.596,15.000],[0.00000000,0.21739299,-0.97608416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_318()
    MoveL [[239.988,95.919,6.000],[0.00000000,0.66582367,-0.74610914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.988,95.919,5.000],[0.00000000,0.66582367,-0.74610914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[239.988,95.919,0.000],[0.00000000,0.66582367,-0.74610914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[236.040,102.877,-5.000],[0.00000000,0.65911382,-0.75204320,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[235.665,103.538,-5.000],[0.00000000,0.65847448,-0.75260305,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[233.388,107.946,-5.000],[0.00000000,0.67163046,-0.74088631,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.110,112.355,-5.000],[0.00000000,0.68420571,-0.72928907,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[228.883,116.443,-5.000],[0.00000000,0.70200234,-0.71217463,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.656,120.531,-5.000],[0.00000000,0.71909887,-0.69490777,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.479,124.299,-5.000],[0.00000000,0.73610053,-0.67687222,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.302,128.067,-5.000],[0.00000000,0.75245009,-0.65864927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[220.175,131.516,-5.000],[0.00000000,0.76882200,-0.63946285,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[218.048,134.966,-5.000],[0.00000000,0.78455911,-0.62005403,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.971,138.098,-5.000],[0.00000000,0.80042100,-0.59943826,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.894,141.230,-5.000],[0.00000000,0.81563748,-0.57856331,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.723,142.855,-5.000],[0.00000000,0.82368393,-0.56704919,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.553,144.480,-5.000],[0.00000000,0.83154158,-0.55546251,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[211.318,144.807,-4.749],[0.00000000,0.83309690,-0.55312706,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[210.578,145.834,-3.957],[0.00000000,0.84304389,-0.53784478,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[209.838,146.862,-3.166],[0.00000000,0.85270228,-0.52239719,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[208.165,148.763,-1.583],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,0.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,5.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,6.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[206.492,150.665,15.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_319()
    MoveL [[247.485,97.231,6.000],[0.00000000,0.66582367,-0.74610914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.485,97.231,5.000],[0.00000000,0.66582367,-0.74610914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[247.485,97.231,0.000],[0.00000000,0.66582367,-0.74610914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[243.538,104.189,-5.000],[0.00000000,0.66734661,-0.74474728,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.900,107.075,-5.000],[0.00000000,0.66797749,-0.74418148,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.363,111.428,-5.000],[0.00000000,0.68592400,-0.72767318,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[236.827,115.781,-5.000],[0.00000000,0.70309968,-0.71109130,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.339,119.810,-5.000],[0.00000000,0.72105927,-0.69287339,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.852,123.839,-5.000],[0.00000000,0.73828281,-0.67449128,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.415,127.545,-5.000],[0.00000000,0.75543372,-0.65522507,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.978,131.250,-5.000],[0.00000000,0.77188908,-0.63575723,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.784,132.941,-5.000],[0.00000000,0.78022335,-0.62550102,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[224.590,134.632,-5.000],[0.00000000,0.78838284,-0.61518493,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.202,138.014,-5.000],[0.00000000,0.80418881,-0.59437393,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[221.033,139.543,-5.000],[0.00000000,0.81224637,-0.58331452,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[219.864,141.073,-5.000],[0.00000000,0.82012436,-0.57218531,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[218.695,142.602,-5.000],[0.00000000,0.82782471,-0.56098685,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[217.527,144.131,-5.000],[0.00000000,0.83534921,-0.54971965,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_96, tBrush \WObj:=wCanvas;
    MoveL [[215.705,146.308,-5.000],[0.00000000,0.84627005,-0.53275416,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.884,148.484,-5.000],[0.00000000,0.85680157,-0.51564627,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[212.950,149.600,-4.091],[0.00000000,0.86205056,-0.50682229,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,0.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,5.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,6.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[208.627,154.514,15.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_320()
    MoveL [[249.900,107.325,6.000],[0.00000000,0.65708298,-0.75381826,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,107.325,5.000],[0.00000000,0.65708298,-0.75381826,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,107.325,0.000],[0.00000000,0.65708298,-0.75381826,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.017,108.969,-1.166],[0.00000000,0.65708298,-0.75381826,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[248.135,110.612,-2.332],[0.00000000,0.67277281,-0.73984914,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[247.626,111.394,-2.915],[0.00000000,0.68316878,-0.73026052,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[247.117,112.176,-3.498],[0.00000000,0.69341447,-0.72053894,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[245.807,114.190,-5.000],[0.00000000,0.70149234,-0.71267699,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[244.175,116.699,-5.000],[0.00000000,0.71131744,-0.70287090,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[242.543,119.207,-5.000],[0.00000000,0.72089168,-0.69304775,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.169,121.192,-5.000],[0.00000000,0.73000851,-0.68343806,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.796,123.177,-5.000],[0.00000000,0.73892693,-0.67378557,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.049,127.148,-5.000],[0.00000000,0.75619141,-0.65435048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[235.700,128.969,-5.000],[0.00000000,0.76488423,-0.64416777,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.351,130.791,-5.000],[0.00000000,0.77338874,-0.63393206,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[233.003,132.612,-5.000],[0.00000000,0.78170901,-0.62364335,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[231.654,134.434,-5.000],[0.00000000,0.78984878,-0.61330164,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.330,136.091,-5.000],[0.00000000,0.79818978,-0.60240607,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.005,137.748,-5.000],[0.00000000,0.80634345,-0.59144758,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[227.681,139.406,-5.000],[0.00000000,0.81431262,-0.58042653,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[226.357,141.063,-5.000],[0.00000000,0.82209986,-0.56934333,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[225.058,142.555,-5.000],[0.00000000,0.83013125,-0.55756802,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[223.758,144.047,-5.000],[0.00000000,0.83796777,-0.54571972,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[222.459,145.540,-5.000],[0.00000000,0.84561126,-0.53379922,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[221.159,147.032,-5.000],[0.00000000,0.85306339,-0.52180729,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[218.095,150.222,-5.000],[0.00000000,0.86376520,-0.50389452,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.062,152.338,-3.166],[0.00000000,0.87060773,-0.49197783,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,0.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,5.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,6.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[212.717,156.141,15.000],[0.00000000,0.86516984,-0.50147897,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[249.900,210.550,6.000],[0.00000000,0.91809901,-0.39635113,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,210.550,5.000],[0.00000000,0.91809901,-0.39635113,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,210.550,0.000],[0.00000000,0.91809901,-0.39635113,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[242.037,212.025,-5.000],[0.00000000,0.91756519,-0.39758537,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[240.491,212.315,-5.000],[0.00000000,0.91746003,-0.39782797,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[231.639,214.034,-5.000],[0.00000000,0.91585316,-0.40151338,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.443,215.708,-5.000],[0.00000000,0.91374052,-0.40629825,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.903,217.336,-5.000],[0.00000000,0.91122106,-0.41191768,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.021,218.919,-5.000],[0.00000000,0.90816669,-0.41860872,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.795,220.457,-5.000],[0.00000000,0.90439018,-0.42670645,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.225,221.950,-5.000],[0.00000000,0.90102720,-0.43376260,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.030,222.846,-5.000],[0.00000000,0.90065839,-0.43452787,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,0.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,5.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,6.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.327,225.006,15.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_323()
    MoveL [[249.900,203.264,6.000],[0.00000000,0.91627043,-0.40056024,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,203.264,5.000],[0.00000000,0.91627043,-0.40056024,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,203.264,0.000],[0.00000000,0.91627043,-0.40056024,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[248.719,203.497,-0.753],[0.00000000,0.91737680,-0.39801985,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_71, tBrush \WObj:=wCanvas;
    MoveL [[242.037,204.737,-5.000],[0.00000000,0.91756722,-0.39758067,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[239.155,205.272,-5.000],[0.00000000,0.91764929,-0.39739122,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[230.239,207.003,-5.000],[0.00000000,0.91585286,-0.40151405,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.970,208.692,-5.000],[0.00000000,0.91374004,-0.40629933,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[214.345,210.339,-5.000],[0.00000000,0.91122026,-0.41191946,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.360,211.946,-5.000],[0.00000000,0.90816527,-0.41861181,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.011,213.515,-5.000],[0.00000000,0.90438751,-0.42671211,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.289,215.048,-5.000],[0.00000000,0.90102543,-0.43376628,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[194.559,215.253,-5.000],[0.00000000,0.90091664,-0.43399217,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,0.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,5.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,6.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[186.856,217.413,15.000],[0.00000000,0.89976656,-0.43637155,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[182.916,212.594,6.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.916,212.594,5.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[182.916,212.594,0.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[183.137,206.995,-3.502],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.232,204.600,-5.000],[0.00000000,0.87521871,0.48372741,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.262,203.841,-5.000],[0.00000000,0.87297786,0.48775984,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[183.446,202.274,-5.000],[0.00000000,0.86327767,0.50472930,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[183.629,200.706,-5.000],[0.00000000,0.85331887,0.52138940,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[183.995,197.571,-5.000],[0.00000000,0.84486512,0.53497937,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.355,194.101,-5.000],[0.00000000,0.83628405,0.54829645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[184.714,190.632,-5.000],[0.00000000,0.82771295,0.56115173,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.067,186.829,-5.000],[0.00000000,0.81885577,0.57399932,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.420,183.027,-5.000],[0.00000000,0.80997724,0.58646131,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.766,178.892,-5.000],[0.00000000,0.80084054,0.59887764,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.112,174.758,-5.000],[0.00000000,0.79165713,0.61096562,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.451,170.293,-5.000],[0.00000000,0.78223330,0.62298561,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.791,165.827,-5.000],[0.00000000,0.77274092,0.63472156,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.252,159.164,-5.000],[0.00000000,0.75882214,0.65129791,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[187.280,158.762,-4.749],[0.00000000,0.75797801,0.65228011,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[187.455,156.236,-3.166],[0.00000000,0.76102934,0.64871746,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.494,153.703,-1.583],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,0.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,5.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,6.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[187.534,151.171,15.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_337()
    MoveL [[189.977,215.434,6.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.977,215.434,5.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[189.977,215.434,0.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[190.294,207.441,-5.000],[0.00000000,0.88243648,0.47043157,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.425,204.125,-5.000],[0.00000000,0.88254500,0.47022796,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.540,200.960,-5.000],[0.00000000,0.87359745,0.48664926,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.656,197.795,-5.000],[0.00000000,0.86460105,0.50245898,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.764,194.302,-5.000],[0.00000000,0.85563610,0.51757788,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.872,190.808,-5.000],[0.00000000,0.84661534,0.53220528,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.974,186.987,-5.000],[0.00000000,0.83742113,0.54655818,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.075,183.166,-5.000],[0.00000000,0.82815379,0.56050094,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.170,179.016,-5.000],[0.00000000,0.81871732,0.57419679,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.264,174.867,-5.000],[0.00000000,0.80919247,0.58754365,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.352,170.389,-5.000],[0.00000000,0.79949925,0.60066709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.439,165.911,-5.000],[0.00000000,0.78970335,0.61348889,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.507,161.833,-5.000],[0.00000000,0.78117480,0.62431236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.576,157.755,-5.000],[0.00000000,0.77256013,0.63494161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[191.600,156.300,-4.091],[0.00000000,0.76946614,0.63868760,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,0.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,5.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,6.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[191.701,149.756,15.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_338()
    MoveL [[197.241,213.161,6.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.241,213.161,5.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[197.241,213.161,0.000],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[197.461,207.604,-3.476],[0.00000000,0.88217465,0.47092237,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.558,205.167,-5.000],[0.00000000,0.88942950,0.45707239,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.588,204.409,-5.000],[0.00000000,0.89164295,0.45273927,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[197.452,201.214,-5.000],[0.00000000,0.89197326,0.45208816,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.316,198.019,-5.000],[0.00000000,0.88288834,0.46958299,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.173,194.502,-5.000],[0.00000000,0.87369327,0.48647720,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.030,190.985,-5.000],[0.00000000,0.86437201,0.50285288,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.880,187.145,-5.000],[0.00000000,0.85495338,0.51870484,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.730,183.305,-5.000],[0.00000000,0.84540623,0.53412387,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.573,179.140,-5.000],[0.00000000,0.83575479,0.54910285,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.416,174.975,-5.000],[0.00000000,0.82597047,0.56371339,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.252,170.485,-5.000],[0.00000000,0.81607324,0.57794850,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.087,165.996,-5.000],[0.00000000,0.80603695,0.59186522,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.968,162.646,-5.000],[0.00000000,0.79635714,0.60482667,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.849,159.297,-5.000],[0.00000000,0.78651056,0.61757683,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.745,156.364,-3.166],[0.00000000,0.77775123,0.62857221,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,0.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,5.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,6.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[195.823,151.300,15.000],[0.00000000,0.76966624,0.63844645,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_339()
    MoveL [[230.456,93.564,6.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.456,93.564,5.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[230.456,93.564,0.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.463,93.904,-5.000],[0.00000000,0.33072987,0.94372547,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.705,93.937,-5.000],[0.00000000,0.33081361,0.94369611,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.145,94.430,-5.000],[0.00000000,0.33387228,0.94261832,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.155,94.986,-5.000],[0.00000000,0.33829757,0.94103919,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.736,95.603,-5.000],[0.00000000,0.34325029,0.93924397,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.890,96.283,-5.000],[0.00000000,0.34882926,0.93718629,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.618,97.023,-5.000],[0.00000000,0.35515916,0.93480585,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.924,97.824,-5.000],[0.00000000,0.36039423,0.93280008,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[166.170,97.908,-5.000],[0.00000000,0.36055600,0.93273757,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,0.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,5.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,6.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[158.220,98.800,15.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_340()
    MoveL [[232.708,86.293,6.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.708,86.293,5.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[232.708,86.293,0.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[224.715,86.634,-5.000],[0.00000000,0.33053038,0.94379535,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.400,86.775,-5.000],[0.00000000,0.33081376,0.94369606,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.780,87.271,-5.000],[0.00000000,0.33387264,0.94261819,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.722,87.831,-5.000],[0.00000000,0.33829806,0.94103901,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.228,88.453,-5.000],[0.00000000,0.34325099,0.93924371,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[182.297,89.139,-5.000],[0.00000000,0.34883029,0.93718591,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.930,89.888,-5.000],[0.00000000,0.35516068,0.93480527,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[166.125,90.700,-5.000],[0.00000000,0.36039514,0.93279973,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.827,91.070,-5.000],[0.00000000,0.36094215,0.93258821,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,0.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,5.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,6.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.877,91.962,15.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_341()
    MoveL [[229.846,79.240,6.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.846,79.240,5.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[229.846,79.240,0.000],[0.00000000,0.32984706,0.94403438,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[221.853,79.581,-5.000],[0.00000000,0.33073014,0.94372537,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[221.095,79.613,-5.000],[0.00000000,0.33081391,0.94369601,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[210.414,80.112,-5.000],[0.00000000,0.33387299,0.94261807,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.290,80.675,-5.000],[0.00000000,0.33829855,0.94103884,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.720,81.303,-5.000],[0.00000000,0.34325168,0.93924346,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[181.705,81.995,-5.000],[0.00000000,0.34883128,0.93718554,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[173.241,82.753,-5.000],[0.00000000,0.35516216,0.93480471,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.326,83.576,-5.000],[0.00000000,0.36039603,0.93279939,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[164.572,83.661,-5.000],[0.00000000,0.36055764,0.93273693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,0.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,5.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,6.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.622,84.553,15.000],[0.00000000,0.36226040,0.93207693,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_342()
    MoveL [[149.689,138.915,6.000],[0.00000000,0.26535161,0.96415171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.689,138.915,5.000],[0.00000000,0.26535161,0.96415171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.689,138.915,0.000],[0.00000000,0.26535161,0.96415171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.852,139.216,-3.653],[0.00000000,0.26470665,0.96432898,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.700,139.322,-5.000],[0.00000000,0.26406209,0.96450568,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.990,139.504,-5.000],[0.00000000,0.26295098,0.96480919,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.530,139.791,-5.000],[0.00000000,0.26091797,0.96536098,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.471,140.077,-5.000],[0.00000000,0.25921788,0.96581887,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.812,140.363,-5.000],[0.00000000,0.25777504,0.96620496,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.554,140.649,-5.000],[0.00000000,0.25653514,0.96653490,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.695,140.934,-5.000],[0.00000000,0.25545814,0.96682012,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.390,141.154,-5.000],[0.00000000,0.25489442,0.96696889,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.236,141.219,-3.653],[0.00000000,0.25472818,0.96701270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,0.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,5.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,6.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.393,141.390,15.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_343()
    MoveL [[149.385,133.032,6.000],[0.00000000,0.26535161,0.96415171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.385,133.032,5.000],[0.00000000,0.26535161,0.96415171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[149.385,133.032,0.000],[0.00000000,0.26535161,0.96415171,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[143.548,133.334,-3.653],[0.00000000,0.26470649,0.96432903,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.396,133.439,-5.000],[0.00000000,0.26405859,0.96450664,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.716,133.619,-5.000],[0.00000000,0.26295073,0.96480926,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.281,133.905,-5.000],[0.00000000,0.26091783,0.96536101,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.242,134.191,-5.000],[0.00000000,0.25921779,0.96581889,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.601,134.476,-5.000],[0.00000000,0.25777499,0.96620498,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[108.357,134.761,-5.000],[0.00000000,0.25653511,0.96653491,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.512,135.046,-5.000],[0.00000000,0.25545812,0.96682012,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.218,135.266,-5.000],[0.00000000,0.25489461,0.96696884,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.064,135.331,-3.653],[0.00000000,0.25472817,0.96701270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,0.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,5.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,6.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[84.222,135.501,15.000],[0.00000000,0.25450028,0.96707270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_344()
    MoveL [[0.100,17.650,6.000],[0.00000000,0.49879034,0.86672268,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,17.650,5.000],[0.00000000,0.49879034,0.86672268,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,17.650,0.000],[0.00000000,0.49879034,0.86672268,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.573,16.886,-1.037],[0.00000000,0.49223599,0.87046179,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[4.060,15.505,-2.815],[0.00000000,0.49021645,0.87160073,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.565,13.938,-4.662],[0.00000000,0.49328076,0.86987016,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[7.009,13.629,-5.000],[0.00000000,0.49366374,0.86965287,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[9.086,12.183,-5.000],[0.00000000,0.49560469,0.86854821,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.618,10.238,-5.000],[0.00000000,0.49713853,0.86767118,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.158,8.102,-5.000],[0.00000000,0.49785682,0.86725924,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.636,5.836,-5.000],[0.00000000,0.49775178,0.86731953,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[16.702,5.775,-4.944],[0.00000000,0.49775181,0.86731951,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[19.247,3.256,-2.706],[0.00000000,0.49682825,0.86784889,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.790,0.546,-0.383],[0.00000000,0.48708937,0.87335213,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,0.000],[0.00000000,0.48665462,0.87359446,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,5.000],[0.00000000,0.48665462,0.87359446,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,6.000],[0.00000000,0.48665462,0.87359446,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[22.211,0.100,15.000],[0.00000000,0.48665462,0.87359446,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_345()
    MoveL [[0.100,25.450,6.000],[0.00000000,0.54811937,0.83640012,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.450,5.000],[0.00000000,0.54811937,0.83640012,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,25.450,0.000],[0.00000000,0.54811937,0.83640012,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.314,24.738,-0.879],[0.00000000,0.53664101,0.84381066,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[2.621,23.983,-1.823],[0.00000000,0.53357080,0.84575540,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[5.216,22.345,-3.741],[0.00000000,0.53313515,0.84603009,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.864,21.186,-5.000],[0.00000000,0.53429871,0.84529574,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[7.787,20.536,-5.000],[0.00000000,0.53503526,0.84482973,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[10.332,18.556,-5.000],[0.00000000,0.53633892,0.84400270,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.852,16.404,-5.000],[0.00000000,0.53698129,0.84359415,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.347,14.081,-5.000],[0.00000000,0.53692228,0.84363171,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.817,11.586,-5.000],[0.00000000,0.53614066,0.84412866,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.261,8.920,-5.000],[0.00000000,0.53462914,0.84508679,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.451,6.352,-5.000],[0.00000000,0.53259498,0.84637024,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[22.681,6.083,-4.779],[0.00000000,0.53239026,0.84649903,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_21, tBrush \WObj:=wCanvas;
    MoveL [[25.075,3.075,-2.376],[0.00000000,0.52268545,0.85252561,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,0.000],[0.00000000,0.52271493,0.85250754,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,5.000],[0.00000000,0.52271493,0.85250754,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,6.000],[0.00000000,0.52271493,0.85250754,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[27.442,0.100,15.000],[0.00000000,0.52271493,0.85250754,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_346()
    MoveL [[0.100,33.544,6.000],[0.00000000,0.53344450,0.84583507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,33.544,5.000],[0.00000000,0.53344450,0.84583507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,33.544,0.000],[0.00000000,0.53344450,0.84583507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.584,32.201,-1.765],[0.00000000,0.53344450,0.84583507,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.329,31.798,-2.294],[0.00000000,0.55241392,0.83356995,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.035,31.330,-2.824],[0.00000000,0.56617488,0.82428515,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[4.740,30.862,-3.353],[0.00000000,0.56674919,0.82389038,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.132,29.883,-4.416],[0.00000000,0.57049473,0.82130126,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[6.875,29.317,-5.000],[0.00000000,0.57022323,0.82148978,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[8.860,27.805,-5.000],[0.00000000,0.56969736,0.82185456,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.514,25.567,-5.000],[0.00000000,0.57105762,0.82090998,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.099,23.173,-5.000],[0.00000000,0.57176788,0.82041544,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.618,20.625,-5.000],[0.00000000,0.57177429,0.82041097,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.076,17.923,-5.000],[0.00000000,0.57104745,0.82091705,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.475,15.070,-5.000],[0.00000000,0.56957620,0.82193853,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.820,12.066,-5.000],[0.00000000,0.56736235,0.82346825,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.114,8.911,-5.000],[0.00000000,0.56441644,0.82549021,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[26.711,8.031,-5.000],[0.00000000,0.56354141,0.82608781,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[27.237,7.257,-4.415],[0.00000000,0.56277928,0.82660721,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[28.360,5.604,-3.166],[0.00000000,0.54209443,0.84031758,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.579,4.020,-1.917],[0.00000000,0.52953735,0.84828662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,0.000],[0.00000000,0.52953735,0.84828662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,5.000],[0.00000000,0.52953735,0.84828662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,6.000],[0.00000000,0.52953735,0.84828662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.449,1.590,15.000],[0.00000000,0.52953735,0.84828662,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_347()
    MoveL [[38.783,31.703,6.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.783,31.703,5.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.783,31.703,0.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.472,34.140,-1.583],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.161,36.578,-3.166],[0.00000000,0.84298633,0.53793499,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.643,39.064,-4.749],[0.00000000,0.83966647,0.54310241,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[40.720,39.459,-5.000],[0.00000000,0.84099563,0.54104192,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[41.387,42.903,-5.000],[0.00000000,0.85243853,0.52282746,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.055,46.348,-5.000],[0.00000000,0.86361264,0.50415593,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.723,49.792,-5.000],[0.00000000,0.87452196,0.48498593,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.391,53.237,-5.000],[0.00000000,0.88516904,0.46526956,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.045,56.409,-5.000],[0.00000000,0.89460597,0.44685586,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.699,59.580,-5.000],[0.00000000,0.90382576,0.42790068,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.354,62.752,-5.000],[0.00000000,0.91282653,0.40834756,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.008,65.924,-5.000],[0.00000000,0.92160481,0.38812958,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[46.229,66.996,-5.000],[0.00000000,0.92660691,0.37603144,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[46.450,68.069,-5.000],[0.00000000,0.93147634,0.36380192,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[46.671,69.141,-5.000],[0.00000000,0.93621097,0.35143851,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_55, tBrush \WObj:=wCanvas;
    MoveL [[46.893,70.213,-5.000],[0.00000000,0.94080855,0.33893846,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[47.114,70.939,-5.000],[0.00000000,0.94215476,0.33517819,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.169,74.403,-2.737],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,0.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,5.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,6.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[49.444,78.592,15.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_348()
    MoveL [[42.370,29.152,6.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.370,29.152,5.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.370,29.152,0.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.150,35.450,-4.091],[0.00000000,0.85477023,0.51900660,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[44.553,36.848,-5.000],[0.00000000,0.85936139,0.51136875,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[45.619,40.546,-5.000],[0.00000000,0.87126044,0.49082100,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.685,44.245,-5.000],[0.00000000,0.88280310,0.46974320,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.752,47.944,-5.000],[0.00000000,0.89399279,0.44808135,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.818,51.642,-5.000],[0.00000000,0.90483035,0.42577229,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.434,53.702,-5.000],[0.00000000,0.91060744,0.41327242,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.051,55.763,-5.000],[0.00000000,0.91627809,0.40054272,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.668,57.823,-5.000],[0.00000000,0.92184127,0.38756764,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.284,59.884,-5.000],[0.00000000,0.92729560,0.37432989,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.901,61.944,-5.000],[0.00000000,0.93263932,0.36081006,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.517,64.004,-5.000],[0.00000000,0.93787019,0.34698631,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.133,66.065,-5.000],[0.00000000,0.94298546,0.33283391,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.750,68.125,-5.000],[0.00000000,0.94798177,0.31832462,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.717,71.299,-5.000],[0.00000000,0.94809551,0.31798571,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,0.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,5.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,6.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.047,78.952,15.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_349()
    MoveL [[46.761,29.448,6.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.761,29.448,5.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[46.761,29.448,0.000],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[47.450,31.885,-1.583],[0.00000000,0.85409601,0.52011538,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.139,34.322,-3.166],[0.00000000,0.86619552,0.49970524,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[48.597,35.503,-3.957],[0.00000000,0.87568976,0.48287415,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[49.056,36.683,-4.749],[0.00000000,0.88486843,0.46584102,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[49.201,37.058,-5.000],[0.00000000,0.88600297,0.46367957,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[50.462,40.306,-5.000],[0.00000000,0.89566162,0.44473618,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.723,43.553,-5.000],[0.00000000,0.90502112,0.42536664,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.984,46.800,-5.000],[0.00000000,0.91408205,0.40552929,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.245,50.048,-5.000],[0.00000000,0.92284307,0.38517616,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.431,53.028,-5.000],[0.00000000,0.93051295,0.36625900,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.617,56.007,-5.000],[0.00000000,0.93792884,0.34682775,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.802,58.987,-5.000],[0.00000000,0.94508431,0.32682662,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.988,61.967,-5.000],[0.00000000,0.95197054,0.30618962,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.607,66.037,-5.000],[0.00000000,0.95475097,0.29740644,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[60.828,66.763,-5.000],[0.00000000,0.95367440,0.30084073,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[61.883,70.226,-2.737],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,0.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,5.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,6.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[63.159,74.416,15.000],[0.00000000,0.94836921,0.31716848,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_350()
    MoveL [[0.100,101.259,6.000],[0.00000000,0.71461108,0.69952199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,101.259,5.000],[0.00000000,0.71461108,0.69952199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,101.259,0.000],[0.00000000,0.71461108,0.69952199,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.681,94.105,-5.000],[0.00000000,0.70658705,0.70762613,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[3.831,93.805,-5.000],[0.00000000,0.70624911,0.70796342,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
    MoveL [[9.555,83.613,-5.000],[0.00000000,0.69622721,0.71782148,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.610,81.734,-3.653],[0.00000000,0.69436457,0.71962340,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,0.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,5.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,6.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[13.568,76.693,15.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_351()
    MoveL [[0.100,114.245,6.000],[0.00000000,0.71903810,0.69497066,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,114.245,5.000],[0.00000000,0.71903810,0.69497066,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,114.245,0.000],[0.00000000,0.71903810,0.69497066,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.643,109.000,-3.643],[0.00000000,0.71496617,0.69915904,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.636,107.069,-5.000],[0.00000000,0.71332607,0.70083231,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.020,96.593,-5.000],[0.00000000,0.70435917,0.70984376,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.635,86.595,-5.000],[0.00000000,0.69595528,0.71808513,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.690,84.716,-3.653],[0.00000000,0.69436520,0.71962280,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,0.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,5.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,6.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.649,79.675,15.000],[0.00000000,0.69092593,0.72292555,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_352()
    MoveL [[34.526,67.208,6.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.526,67.208,5.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.526,67.208,0.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[37.590,65.224,-2.281],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[38.184,64.839,-2.723],[0.00000000,0.36518257,0.93093592,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[38.778,64.455,-3.166],[0.00000000,0.35197153,0.93601071,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_42, tBrush \WObj:=wCanvas;
    MoveL [[40.045,63.824,-4.050],[0.00000000,0.33316258,0.94286939,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[41.313,63.194,-4.935],[0.00000000,0.33132882,0.94351535,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[41.408,63.152,-5.000],[0.00000000,0.33123032,0.94354993,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_06, tBrush \WObj:=wCanvas;
    MoveL [[44.023,61.983,-5.000],[0.00000000,0.32858695,0.94447372,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.910,60.820,-5.000],[0.00000000,0.32757614,0.94482478,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.977,59.706,-5.000],[0.00000000,0.32816810,0.94461934,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[53.224,58.640,-5.000],[0.00000000,0.33024520,0.94389518,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.652,57.624,-5.000],[0.00000000,0.33370248,0.94267845,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.262,56.656,-5.000],[0.00000000,0.33844862,0.94098487,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.055,55.739,-5.000],[0.00000000,0.34191017,0.93973264,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[72.192,54.054,-5.000],[0.00000000,0.35996880,0.93296434,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.628,53.313,-5.000],[0.00000000,0.37764354,0.92595105,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[81.065,52.572,-5.000],[0.00000000,0.39565072,0.91840106,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[81.808,52.420,-5.000],[0.00000000,0.39638036,0.91808638,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,0.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,5.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,6.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[89.645,50.813,15.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_353()
    MoveL [[31.031,64.532,6.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.031,64.532,5.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.031,64.532,0.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.525,60.975,-4.091],[0.00000000,0.37273846,0.92793644,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[37.765,60.214,-5.000],[0.00000000,0.37240192,0.92807155,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[39.099,59.395,-5.000],[0.00000000,0.37206896,0.92820509,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[41.859,57.868,-5.000],[0.00000000,0.36748815,0.93002820,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.803,56.395,-5.000],[0.00000000,0.36470604,0.93112271,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.932,54.976,-5.000],[0.00000000,0.36360624,0.93155274,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.246,53.610,-5.000],[0.00000000,0.36407677,0.93136894,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.746,52.298,-5.000],[0.00000000,0.36601399,0.93060935,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.430,51.039,-5.000],[0.00000000,0.36932500,0.92930030,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.299,49.834,-5.000],[0.00000000,0.37117238,0.92856398,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[70.592,47.585,-5.000],[0.00000000,0.38703896,0.92206336,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[79.625,45.550,-5.000],[0.00000000,0.40847985,0.91276734,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[82.876,44.884,-5.000],[0.00000000,0.40718378,0.91334625,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,0.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,5.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,6.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[90.713,43.277,15.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_354()
    MoveL [[30.020,60.248,6.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.020,60.248,5.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.020,60.248,0.000],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.916,58.374,-2.156],[0.00000000,0.37832048,0.92567468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[34.272,57.495,-3.166],[0.00000000,0.39076972,0.92048847,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[35.579,56.545,-4.176],[0.00000000,0.41071484,0.91176385,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[36.646,55.770,-5.000],[0.00000000,0.40794231,0.91300770,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[36.886,55.595,-5.000],[0.00000000,0.40732014,0.91328544,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_15, tBrush \WObj:=wCanvas;
    MoveL [[39.695,53.753,-5.000],[0.00000000,0.40148477,0.91586570,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.696,51.970,-5.000],[0.00000000,0.39746353,0.91761797,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.888,50.246,-5.000],[0.00000000,0.39515017,0.91861654,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.269,48.580,-5.000],[0.00000000,0.39443985,0.91892176,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.839,46.972,-5.000],[0.00000000,0.39523360,0.91858064,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.597,45.422,-5.000],[0.00000000,0.39744123,0.91762763,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.543,43.929,-5.000],[0.00000000,0.39802799,0.91737327,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.992,41.115,-5.000],[0.00000000,0.41211111,0.91113360,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[73.970,39.714,-5.000],[0.00000000,0.42038692,0.90734494,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.185,38.528,-5.000],[0.00000000,0.42049018,0.90729709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[78.929,38.375,-5.000],[0.00000000,0.41765166,0.90860722,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[82.476,37.648,-2.737],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,0.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,5.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,6.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[86.766,36.769,15.000],[0.00000000,0.40405575,0.91473436,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_355()
    MoveL [[173.634,66.703,6.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.634,66.703,5.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.634,66.703,0.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[176.067,67.406,-1.583],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[178.501,68.108,-3.166],[0.00000000,0.05966174,-0.99821865,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[180.870,69.001,-4.749],[0.00000000,0.06318374,-0.99800191,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[181.247,69.143,-5.000],[0.00000000,0.05979941,-0.99821041,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[183.478,69.984,-5.000],[0.00000000,0.03965085,-0.99921360,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[185.709,70.825,-5.000],[0.00000000,0.01935090,-0.99981275,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.669,71.476,-5.000],[0.00000000,0.00187749,-0.99999824,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[189.628,72.126,-5.000],[0.00000000,0.01570842,0.99987662,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.588,72.776,-5.000],[0.00000000,0.03341316,0.99944162,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.547,73.427,-5.000],[0.00000000,0.05124372,0.99868618,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[195.663,74.047,-5.000],[0.00000000,0.06862403,0.99764259,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[197.778,74.668,-5.000],[0.00000000,0.08614823,0.99628233,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[199.894,75.289,-5.000],[0.00000000,0.10382664,0.99459541,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.009,75.910,-5.000],[0.00000000,0.12167081,0.99257051,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.431,76.540,-5.000],[0.00000000,0.14036762,0.99009946,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.852,77.171,-5.000],[0.00000000,0.15928899,0.98723200,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[208.972,77.722,-5.000],[0.00000000,0.18408186,0.98291092,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[211.091,78.274,-5.000],[0.00000000,0.20901288,0.97791289,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[211.840,78.397,-5.000],[0.00000000,0.21291960,0.97706972,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[215.413,78.982,-2.737],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,0.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,5.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,6.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[219.734,79.690,15.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_356()
    MoveL [[173.361,62.310,6.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.361,62.310,5.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[173.361,62.310,0.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[179.650,64.125,-4.091],[0.00000000,0.03512652,-0.99938287,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[181.055,64.502,-5.000],[0.00000000,0.02296561,-0.99973626,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[183.976,65.286,-5.000],[0.00000000,0.00246693,0.99999696,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[186.898,66.071,-5.000],[0.00000000,0.02811780,0.99960462,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.860,66.528,-5.000],[0.00000000,0.04480298,0.99899584,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[190.822,66.985,-5.000],[0.00000000,0.06158741,0.99810169,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[192.785,67.442,-5.000],[0.00000000,0.07847780,0.99691586,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[194.747,67.898,-5.000],[0.00000000,0.09548155,0.99543120,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.860,68.326,-5.000],[0.00000000,0.11211411,0.99369534,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[198.972,68.753,-5.000],[0.00000000,0.12887925,0.99166029,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[201.085,69.181,-5.000],[0.00000000,0.14578749,0.98931593,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[203.198,69.608,-5.000],[0.00000000,0.16285057,0.98665074,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[205.461,70.006,-5.000],[0.00000000,0.17900409,0.98384833,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.724,70.404,-5.000],[0.00000000,0.19534758,0.98073407,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.987,70.802,-5.000],[0.00000000,0.21189906,0.97729156,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.250,71.200,-5.000],[0.00000000,0.22867912,0.97350186,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[215.525,71.737,-5.000],[0.00000000,0.22950854,0.97330665,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,0.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,5.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,6.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[223.419,73.030,15.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_357()
    MoveL [[175.933,58.738,6.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.933,58.738,5.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[175.933,58.738,0.000],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[178.366,59.440,-1.583],[0.00000000,0.03978929,-0.99920809,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.583,59.791,-2.374],[0.00000000,0.02464307,-0.99969631,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[180.799,60.142,-3.166],[0.00000000,0.00949120,-0.99995496,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[182.049,60.344,-3.957],[0.00000000,0.01419023,0.99989931,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[183.300,60.545,-4.749],[0.00000000,0.03789608,0.99928169,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[183.697,60.609,-5.000],[0.00000000,0.04116641,0.99915230,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[185.891,60.962,-5.000],[0.00000000,0.05930115,0.99824014,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.086,61.316,-5.000],[0.00000000,0.07754451,0.99698889,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[190.051,61.580,-5.000],[0.00000000,0.09334215,0.99563409,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[192.017,61.843,-5.000],[0.00000000,0.10922759,0.99401677,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[193.982,62.107,-5.000],[0.00000000,0.12520797,0.99213052,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[195.947,62.370,-5.000],[0.00000000,0.14129103,0.98996810,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_99, tBrush \WObj:=wCanvas;
    MoveL [[198.057,62.604,-5.000],[0.00000000,0.15709003,0.98758429,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[200.167,62.839,-5.000],[0.00000000,0.17301175,0.98491976,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.277,63.073,-5.000],[0.00000000,0.18906691,0.98196421,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.386,63.307,-5.000],[0.00000000,0.20526741,0.97870593,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[206.717,63.518,-5.000],[0.00000000,0.22191077,0.97506698,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[209.048,63.730,-5.000],[0.00000000,0.23874222,0.97108298,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.409,64.126,-5.000],[0.00000000,0.24895273,0.96851564,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[214.158,64.249,-5.000],[0.00000000,0.24593499,0.96928633,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[217.731,64.834,-2.737],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,0.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,5.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,6.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[222.053,65.543,15.000],[0.00000000,0.23150749,0.97283312,0.00000000],[0,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[135.984,160.840,6.000],[0.00000000,0.76089469,0.64887539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.984,160.840,5.000],[0.00000000,0.76089469,0.64887539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[135.984,160.840,0.000],[0.00000000,0.76089469,0.64887539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[137.861,155.304,-3.653],[0.00000000,0.76355085,0.64574771,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.519,153.252,-5.000],[0.00000000,0.76868942,0.63962221,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[138.832,152.276,-5.000],[0.00000000,0.77111615,0.63669450,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[139.751,149.077,-5.000],[0.00000000,0.78251368,0.62263339,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.429,142.163,-5.000],[0.00000000,0.79629394,0.60490988,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.889,134.567,-5.000],[0.00000000,0.80962419,0.58694861,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.128,126.292,-5.000],[0.00000000,0.82076615,0.57126433,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.901,119.481,-5.000],[0.00000000,0.82634443,0.56316506,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.143,117.340,-3.653],[0.00000000,0.82808182,0.56060727,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,0.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,5.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,6.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[145.709,111.522,15.000],[0.00000000,0.83032318,0.55728216,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_363()
    MoveL [[150.594,115.137,6.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.594,115.137,5.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[150.594,115.137,0.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[149.758,107.181,-5.000],[0.00000000,0.91464894,0.40424907,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[149.679,106.426,-5.000],[0.00000000,0.91472723,0.40407189,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[147.685,88.957,-5.000],[0.00000000,0.91733485,0.39811653,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.322,70.983,-5.000],[0.00000000,0.92059827,0.39051098,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.591,52.504,-5.000],[0.00000000,0.92361066,0.38333191,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.491,33.519,-5.000],[0.00000000,0.92573548,0.37817167,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[139.363,32.771,-5.000],[0.00000000,0.92579464,0.37802684,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,0.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,5.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,6.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[138.017,24.885,15.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_364()
    MoveL [[143.733,118.431,6.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.733,118.431,5.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[143.733,118.431,0.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[142.897,110.475,-5.000],[0.00000000,0.91446229,0.40467113,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.550,107.175,-5.000],[0.00000000,0.91472733,0.40407166,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.570,89.831,-5.000],[0.00000000,0.91733503,0.39811611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.223,71.975,-5.000],[0.00000000,0.92059842,0.39051063,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.508,53.606,-5.000],[0.00000000,0.92361078,0.38333161,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.425,34.725,-5.000],[0.00000000,0.92573554,0.37817153,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.867,31.454,-5.000],[0.00000000,0.92593556,0.37768152,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,0.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,5.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,6.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.520,23.568,15.000],[0.00000000,0.92641673,0.37649972,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_365()
    MoveL [[136.336,116.635,6.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.336,116.635,5.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[136.336,116.635,0.000],[0.00000000,0.91382168,0.40611567,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[135.500,108.679,-5.000],[0.00000000,0.91464913,0.40424865,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[135.421,107.924,-5.000],[0.00000000,0.91472743,0.40407143,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[133.456,90.706,-5.000],[0.00000000,0.91733522,0.39811568,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.124,72.967,-5.000],[0.00000000,0.92059857,0.39051027,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.425,54.709,-5.000],[0.00000000,0.92361091,0.38333131,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.359,35.931,-5.000],[0.00000000,0.92573560,0.37817140,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[125.231,35.183,-5.000],[0.00000000,0.92579474,0.37802659,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,0.000],[0.00000000,0.92641673,0.37649972,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,5.000],[0.00000000,0.92641673,0.37649972,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,6.000],[0.00000000,0.92641673,0.37649972,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[123.885,27.297,15.000],[0.00000000,0.92641673,0.37649972,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[31.706,29.162,6.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.706,29.162,5.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[31.706,29.162,0.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.517,37.121,-5.000],[0.00000000,0.91437637,0.40486524,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.594,37.876,-5.000],[0.00000000,0.91449112,0.40460597,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[34.037,50.418,-5.000],[0.00000000,0.91858214,0.39523013,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.759,62.435,-5.000],[0.00000000,0.92422360,0.38185171,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.763,73.928,-5.000],[0.00000000,0.93013928,0.36720693,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.051,84.898,-5.000],[0.00000000,0.93632063,0.35114623,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.624,95.347,-5.000],[0.00000000,0.94106547,0.33822445,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[42.819,96.080,-5.000],[0.00000000,0.94120574,0.33783391,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,0.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,5.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,6.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[44.881,103.810,15.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_372()
    MoveL [[38.579,25.890,6.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.579,25.890,5.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[38.579,25.890,0.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[39.389,33.849,-5.000],[0.00000000,0.91410227,0.40548372,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[39.725,37.150,-5.000],[0.00000000,0.91449070,0.40460691,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[41.146,49.502,-5.000],[0.00000000,0.91858122,0.39523226,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.839,61.313,-5.000],[0.00000000,0.92422249,0.38185441,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.804,72.583,-5.000],[0.00000000,0.93013793,0.36721034,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.041,83.312,-5.000],[0.00000000,0.93631901,0.35115054,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.550,93.500,-5.000],[0.00000000,0.94106460,0.33822686,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.405,96.706,-5.000],[0.00000000,0.94153880,0.33690457,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,0.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,5.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,6.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[52.467,104.436,15.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_373()
    MoveL [[45.969,27.710,6.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.969,27.710,5.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[45.969,27.710,0.000],[0.00000000,0.91316234,0.40759606,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[46.780,35.669,-5.000],[0.00000000,0.91437559,0.40486699,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[46.856,36.424,-5.000],[0.00000000,0.91449027,0.40460788,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[48.256,48.586,-5.000],[0.00000000,0.91858027,0.39523447,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[49.919,60.191,-5.000],[0.00000000,0.92422133,0.38185721,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.845,71.238,-5.000],[0.00000000,0.93013652,0.36721390,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.032,81.726,-5.000],[0.00000000,0.93631731,0.35115508,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.476,91.653,-5.000],[0.00000000,0.94106369,0.33822941,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[56.672,92.386,-5.000],[0.00000000,0.94120412,0.33783844,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,0.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,5.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,6.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[58.733,100.116,15.000],[0.00000000,0.94267439,0.33371395,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_374()
    MoveL [[69.342,94.633,6.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.342,94.633,5.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[69.342,94.633,0.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[68.780,97.102,-1.583],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[68.217,99.571,-3.166],[0.00000000,0.71328678,0.70087230,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[68.036,100.825,-3.957],[0.00000000,0.72519189,0.68854682,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[67.855,102.078,-4.749],[0.00000000,0.73689878,0.67600310,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[67.797,102.476,-5.000],[0.00000000,0.73809118,0.67470097,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[67.365,105.466,-5.000],[0.00000000,0.74702628,0.66479451,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.828,108.796,-5.000],[0.00000000,0.75573972,0.65487210,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[66.292,112.126,-5.000],[0.00000000,0.76443712,0.64469829,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[65.643,115.839,-5.000],[0.00000000,0.77359890,0.63367558,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.995,119.553,-5.000],[0.00000000,0.78274803,0.62233876,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[64.235,123.649,-5.000],[0.00000000,0.79222314,0.61023151,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[63.475,127.746,-5.000],[0.00000000,0.80169248,0.59773671,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.604,132.226,-5.000],[0.00000000,0.81140206,0.58448841,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.733,136.706,-5.000],[0.00000000,0.82111636,0.57076083,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.768,146.433,-5.000],[0.00000000,0.83468399,0.55072919,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[59.579,147.168,-5.000],[0.00000000,0.83406240,0.55167011,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,0.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,5.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,6.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[57.589,154.917,15.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_375()
    MoveL [[65.630,92.269,6.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.630,92.269,5.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[65.630,92.269,0.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[64.175,98.650,-4.091],[0.00000000,0.69828678,0.71581812,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[63.846,100.067,-5.000],[0.00000000,0.70365216,0.71054461,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[62.840,104.399,-5.000],[0.00000000,0.71993908,0.69403726,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[62.062,107.657,-5.000],[0.00000000,0.73056412,0.68284410,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[61.283,110.915,-5.000],[0.00000000,0.74113567,0.67135528,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.393,114.556,-5.000],[0.00000000,0.75185776,0.65932534,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.503,118.198,-5.000],[0.00000000,0.76253666,0.64694501,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[58.501,122.223,-5.000],[0.00000000,0.77331690,0.63401969,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.500,126.248,-5.000],[0.00000000,0.78406651,0.62067681,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.387,130.657,-5.000],[0.00000000,0.79489191,0.60675106,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.274,135.065,-5.000],[0.00000000,0.80570209,0.59232098,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.049,139.858,-5.000],[0.00000000,0.81666296,0.57711491,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.825,144.650,-5.000],[0.00000000,0.82762357,0.56128356,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.000,147.864,-5.000],[0.00000000,0.82757160,0.56136017,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,0.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,5.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,6.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[50.009,155.612,15.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_376()
    MoveL [[61.259,92.790,6.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.259,92.790,5.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[61.259,92.790,0.000],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[60.696,95.259,-1.583],[0.00000000,0.69899504,0.71512652,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[60.133,97.729,-3.166],[0.00000000,0.68280323,0.73060232,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[59.352,100.138,-4.749],[0.00000000,0.67683814,0.73613187,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[59.228,100.520,-5.000],[0.00000000,0.67859280,0.73451468,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[58.315,103.332,-5.000],[0.00000000,0.69142621,0.72244709,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[57.295,106.517,-5.000],[0.00000000,0.70412052,0.71008048,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[56.275,109.703,-5.000],[0.00000000,0.71671888,0.69736221,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[55.143,113.273,-5.000],[0.00000000,0.72910984,0.68439670,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[54.011,116.843,-5.000],[0.00000000,0.74142401,0.67103684,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[52.767,120.796,-5.000],[0.00000000,0.75358752,0.65734759,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[51.524,124.750,-5.000],[0.00000000,0.76569358,0.64320552,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[50.169,129.087,-5.000],[0.00000000,0.77769307,0.62864417,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[48.814,133.425,-5.000],[0.00000000,0.78965607,0.61354975,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[47.348,138.146,-5.000],[0.00000000,0.80514895,0.59307265,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[46.615,140.506,-5.000],[0.00000000,0.81280589,0.58253462,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[45.882,142.867,-5.000],[0.00000000,0.82040301,0.57178571,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[45.693,143.602,-5.000],[0.00000000,0.82101836,0.57090179,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,0.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,5.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,6.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.703,151.350,15.000],[0.00000000,0.82744630,0.56154486,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_377()
    MoveL [[30.009,185.004,6.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.009,185.004,5.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[30.009,185.004,0.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.283,191.285,-4.071],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_88, tBrush \WObj:=wCanvas;
    MoveL [[27.889,192.718,-5.000],[0.00000000,0.83402715,0.55172341,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.688,193.450,-5.000],[0.00000000,0.83968182,0.54307867,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[27.361,195.672,-5.000],[0.00000000,0.84549325,0.53398610,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.035,197.894,-5.000],[0.00000000,0.83501225,0.55023135,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.655,200.471,-5.000],[0.00000000,0.82443958,0.56594998,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.275,203.049,-5.000],[0.00000000,0.81379875,0.58114679,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.840,205.991,-5.000],[0.00000000,0.80304477,0.59591869,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.404,208.933,-5.000],[0.00000000,0.79220796,0.61025122,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.911,212.245,-5.000],[0.00000000,0.78128185,0.62417840,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.418,215.557,-5.000],[0.00000000,0.77026082,0.63772899,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.866,219.241,-5.000],[0.00000000,0.75915015,0.65091554,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.315,222.926,-5.000],[0.00000000,0.74793293,0.66377431,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.531,228.141,-5.000],[0.00000000,0.73340245,0.67979471,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[22.471,228.539,-4.749],[0.00000000,0.73228636,0.68099684,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[22.094,231.043,-3.166],[0.00000000,0.71505061,0.69907269,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.571,233.521,-1.583],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,0.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,5.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,6.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.047,235.999,15.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_378()
    MoveL [[37.600,184.436,6.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.600,184.436,5.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[37.600,184.436,0.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.479,192.150,-5.000],[0.00000000,0.82368333,0.56705006,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.600,195.350,-5.000],[0.00000000,0.82409265,0.56645503,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.046,197.447,-5.000],[0.00000000,0.81455911,0.58008055,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.492,199.543,-5.000],[0.00000000,0.80510327,0.59313466,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.878,202.019,-5.000],[0.00000000,0.79581721,0.60553692,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.264,204.496,-5.000],[0.00000000,0.78658206,0.61748576,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.590,207.352,-5.000],[0.00000000,0.77686548,0.62966660,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.915,210.208,-5.000],[0.00000000,0.76715502,0.64146175,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.181,213.443,-5.000],[0.00000000,0.75708026,0.65332188,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.447,216.679,-5.000],[0.00000000,0.74697842,0.66484828,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.653,220.294,-5.000],[0.00000000,0.73657905,0.67635146,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.859,223.910,-5.000],[0.00000000,0.72612599,0.68756167,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.454,230.477,-5.000],[0.00000000,0.70815599,0.70605602,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[26.150,231.900,-4.091],[0.00000000,0.70423335,0.70996858,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,0.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,5.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,6.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[24.797,238.304,15.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_379()
    MoveL [[43.833,188.804,6.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.833,188.804,5.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.833,188.804,0.000],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.074,195.205,-4.149],[0.00000000,0.82269474,0.56848339,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[41.713,196.518,-5.000],[0.00000000,0.81260491,0.58281494,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.512,197.250,-5.000],[0.00000000,0.80687255,0.59072556,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[41.121,198.235,-5.000],[0.00000000,0.79270682,0.60960306,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[40.730,199.221,-5.000],[0.00000000,0.77818531,0.62803473,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_53, tBrush \WObj:=wCanvas;
    MoveL [[39.949,201.193,-5.000],[0.00000000,0.77142522,0.63631999,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.252,205.942,-5.000],[0.00000000,0.75694164,0.65348248,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.427,211.482,-5.000],[0.00000000,0.74042892,0.67213467,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.452,214.641,-5.000],[0.00000000,0.73143846,0.68190746,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.476,217.801,-5.000],[0.00000000,0.72248152,0.69139023,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.439,221.347,-5.000],[0.00000000,0.71294596,0.70121898,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.402,224.894,-5.000],[0.00000000,0.70340430,0.71078998,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.995,229.930,-5.000],[0.00000000,0.69005722,0.72375482,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[30.887,230.318,-4.749],[0.00000000,0.68902732,0.72473536,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[30.206,232.757,-3.166],[0.00000000,0.69318947,0.72075541,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.682,235.235,-1.583],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,0.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,5.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,6.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.159,237.713,15.000],[0.00000000,0.70466237,0.70954277,0.00000000],[-1,0,-1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_380()
    MoveL [[21.071,118.435,6.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.071,118.435,5.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[21.071,118.435,0.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[20.004,112.688,-3.653],[0.00000000,0.90194186,0.43185749,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.574,110.576,-5.000],[0.00000000,0.90367340,0.42822236,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.491,105.255,-5.000],[0.00000000,0.90797167,0.41903156,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.858,98.591,-5.000],[0.00000000,0.91564680,0.40198375,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.998,95.549,-5.000],[0.00000000,0.92177000,0.38773711,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.110,92.702,-5.000],[0.00000000,0.92717041,0.37463987,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.195,90.050,-5.000],[0.00000000,0.93299351,0.35989319,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.255,87.595,-5.000],[0.00000000,0.93925997,0.34320650,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.291,85.338,-5.000],[0.00000000,0.94597813,0.32423045,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.306,83.280,-5.000],[0.00000000,0.95313430,0.30254752,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_95, tBrush \WObj:=wCanvas;
    MoveL [[10.405,81.609,-5.000],[0.00000000,0.95903186,0.28329825,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[10.304,81.423,-4.868],[0.00000000,0.95966559,0.28114401,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_12, tBrush \WObj:=wCanvas;
    MoveL [[9.797,80.570,-4.247],[0.00000000,0.96447469,0.26417525,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[9.288,79.767,-3.653],[0.00000000,0.96739985,0.25325387,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,0.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,5.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,6.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.080,74.881,15.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_381()
    MoveL [[26.863,117.359,6.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.863,117.359,5.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[26.863,117.359,0.000],[0.00000000,0.90008097,0.43572268,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.796,111.612,-3.653],[0.00000000,0.90194432,0.43185235,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.366,109.501,-5.000],[0.00000000,0.90363013,0.42831366,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.241,103.972,-5.000],[0.00000000,0.90797823,0.41901734,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.546,97.058,-5.000],[0.00000000,0.91565236,0.40197108,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.645,93.873,-5.000],[0.00000000,0.92177356,0.38772865,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.707,90.866,-5.000],[0.00000000,0.92717513,0.37462819,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.732,88.038,-5.000],[0.00000000,0.93299980,0.35987688,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.716,85.388,-5.000],[0.00000000,0.93926838,0.34318349,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.659,82.913,-5.000],[0.00000000,0.94598936,0.32419768,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.559,80.613,-5.000],[0.00000000,0.95314922,0.30250053,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.411,78.487,-5.000],[0.00000000,0.95967640,0.28110713,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[15.341,78.369,-5.000],[0.00000000,0.96026068,0.27910470,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[14.818,77.489,-4.360],[0.00000000,0.96448017,0.26415525,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_6, tBrush \WObj:=wCanvas;
    MoveL [[14.212,76.533,-3.653],[0.00000000,0.96740271,0.25324295,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,0.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,5.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,6.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.004,71.647,15.000],[0.00000000,0.96838040,0.24947824,0.00000000],[-1,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_382()
    MoveL [[0.100,63.633,6.000],[0.00000000,0.91901814,-0.39421525,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,63.633,5.000],[0.00000000,0.91901814,-0.39421525,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,63.633,0.000],[0.00000000,0.91901814,-0.39421525,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[1.936,62.352,-1.399],[0.00000000,0.91901814,-0.39421525,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.028,62.289,-1.469],[0.00000000,0.92514009,-0.37962590,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.119,62.225,-1.538],[0.00000000,0.93103045,-0.36494151,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.210,62.162,-1.608],[0.00000000,0.93668774,-0.35016577,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.301,62.098,-1.677],[0.00000000,0.94211056,-0.33530238,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.405,62.059,-1.746],[0.00000000,0.94679953,-0.32182394,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.509,62.021,-1.816],[0.00000000,0.95129537,-0.30828092,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.613,61.982,-1.885],[0.00000000,0.95559720,-0.29467609,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[2.717,61.943,-1.955],[0.00000000,0.95970418,-0.28101226,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_07, tBrush \WObj:=wCanvas;
    MoveL [[3.133,61.789,-2.232],[0.00000000,0.95995415,-0.28015714,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[4.000,61.494,-2.805],[0.00000000,0.96031522,-0.27891698,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_54, tBrush \WObj:=wCanvas;
    MoveL [[4.902,61.214,-3.395],[0.00000000,0.96041882,-0.27856002,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_56, tBrush \WObj:=wCanvas;
    MoveL [[5.840,60.949,-4.004],[0.00000000,0.96028031,-0.27903714,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_57, tBrush \WObj:=wCanvas;
    MoveL [[6.814,60.698,-4.633],[0.00000000,0.95991157,-0.28030300,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[7.387,60.564,-5.000],[0.00000000,0.95998078,-0.28006590,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[7.826,60.462,-5.000],[0.00000000,0.96002668,-0.27990852,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_23, tBrush \WObj:=wCanvas;
    MoveL [[9.963,60.031,-5.000],[0.00000000,0.95744188,-0.28862614,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.255,59.658,-5.000],[0.00000000,0.95477583,-0.29732663,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.705,59.342,-5.000],[0.00000000,0.95123949,-0.30845330,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.315,59.085,-5.000],[0.00000000,0.94677722,-0.32188958,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[18.702,58.986,-5.000],[0.00000000,0.94422445,-0.32930257,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[19.395,58.937,-5.000],[0.00000000,0.93660779,-0.35037959,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[20.088,58.888,-5.000],[0.00000000,0.92849168,-0.37135319,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_35, tBrush \WObj:=wCanvas;
    MoveL [[20.833,58.743,-5.000],[0.00000000,0.92227818,-0.38652679,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[21.452,58.623,-4.606],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_37, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,0.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,5.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,6.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.687,57.222,15.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_383()
    MoveL [[0.100,58.650,6.000],[0.00000000,0.91527156,-0.40283740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.650,5.000],[0.00000000,0.91527156,-0.40283740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,58.650,0.000],[0.00000000,0.91527156,-0.40283740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.479,58.375,-0.293],[0.00000000,0.91275224,-0.40851358,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[0.858,58.099,-0.586],[0.00000000,0.91953006,-0.39301969,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[1.262,57.860,-0.879],[0.00000000,0.92628424,-0.37682555,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_28, tBrush \WObj:=wCanvas;
    MoveL [[1.759,57.566,-1.240],[0.00000000,0.92680045,-0.37555415,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_34, tBrush \WObj:=wCanvas;
    MoveL [[2.700,57.048,-1.911],[0.00000000,0.92813207,-0.37225107,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_63, tBrush \WObj:=wCanvas;
    MoveL [[3.683,56.548,-2.601],[0.00000000,0.92910998,-0.36980353,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_65, tBrush \WObj:=wCanvas;
    MoveL [[4.708,56.065,-3.309],[0.00000000,0.92975060,-0.36818994,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_67, tBrush \WObj:=wCanvas;
    MoveL [[5.775,55.598,-4.037],[0.00000000,0.93124414,-0.36439587,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[7.210,55.036,-5.000],[0.00000000,0.93028228,-0.36684448,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[8.032,54.714,-5.000],[0.00000000,0.92969166,-0.36833873,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_44, tBrush \WObj:=wCanvas;
    MoveL [[10.456,53.898,-5.000],[0.00000000,0.92823485,-0.37199472,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.046,53.148,-5.000],[0.00000000,0.92562583,-0.37843999,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.802,52.466,-5.000],[0.00000000,0.92185026,-0.38754625,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.725,51.850,-5.000],[0.00000000,0.91529209,-0.40279075,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.983,51.219,-5.000],[0.00000000,0.91577270,-0.40169684,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,0.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,5.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,6.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.837,49.698,15.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_384()
    MoveL [[0.100,53.266,6.000],[0.00000000,0.87040015,-0.49234498,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.266,5.000],[0.00000000,0.87040015,-0.49234498,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,53.266,0.000],[0.00000000,0.87040015,-0.49234498,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.299,53.074,-0.173],[0.00000000,0.86882115,-0.49512605,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.399,52.978,-0.259],[0.00000000,0.87689854,-0.48067551,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.498,52.883,-0.345],[0.00000000,0.88473494,-0.46609451,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.611,52.802,-0.432],[0.00000000,0.89242916,-0.45118754,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[0.723,52.722,-0.518],[0.00000000,0.89987176,-0.43615459,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_08, tBrush \WObj:=wCanvas;
    MoveL [[1.527,52.147,-1.136],[0.00000000,0.89914566,-0.43764950,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_58, tBrush \WObj:=wCanvas;
    MoveL [[2.602,51.431,-1.943],[0.00000000,0.90059741,-0.43465423,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[3.723,50.734,-2.768],[0.00000000,0.90319716,-0.42922592,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_78, tBrush \WObj:=wCanvas;
    MoveL [[4.912,50.065,-3.621],[0.00000000,0.90235486,-0.43099387,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[6.101,49.397,-4.473],[0.00000000,0.90251080,-0.43066722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.857,49.024,-5.000],[0.00000000,0.90272608,-0.43021578,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[7.325,48.794,-5.000],[0.00000000,0.90284713,-0.42996169,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_26, tBrush \WObj:=wCanvas;
    MoveL [[8.657,48.137,-5.000],[0.00000000,0.90206932,-0.43159118,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[11.387,46.954,-5.000],[0.00000000,0.90025742,-0.43535798,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.289,45.846,-5.000],[0.00000000,0.89708758,-0.44185278,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[15.826,45.329,-5.000],[0.00000000,0.89508453,-0.44589649,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[17.362,44.812,-5.000],[0.00000000,0.90313886,-0.42934858,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[18.107,44.668,-5.000],[0.00000000,0.90971960,-0.41522312,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[18.954,44.504,-4.461],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_51, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,0.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,5.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,6.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[25.961,43.147,15.000],[0.00000000,0.91692603,-0.39905722,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_385()
    MoveL [[11.710,60.517,6.000],[0.00000000,0.65338112,-0.75702913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.710,60.517,5.000],[0.00000000,0.65338112,-0.75702913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.710,60.517,0.000],[0.00000000,0.65338112,-0.75702913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[13.653,55.004,-3.653],[0.00000000,0.65347022,-0.75695223,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.370,52.972,-5.000],[0.00000000,0.65354454,-0.75688806,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.440,47.107,-5.000],[0.00000000,0.65375898,-0.75670285,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[19.026,39.802,-5.000],[0.00000000,0.65419315,-0.75632753,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.412,33.089,-5.000],[0.00000000,0.65470704,-0.75588272,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.598,26.968,-5.000],[0.00000000,0.65532491,-0.75534711,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.584,21.440,-5.000],[0.00000000,0.65608195,-0.75468966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.636,18.532,-5.000],[0.00000000,0.65647524,-0.75434757,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.368,16.505,-3.653],[0.00000000,0.65674916,-0.75410910,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,0.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,5.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,6.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.364,11.011,15.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_386()
    MoveL [[6.155,58.559,6.000],[0.00000000,0.65338112,-0.75702913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.155,58.559,5.000],[0.00000000,0.65338112,-0.75702913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[6.155,58.559,0.000],[0.00000000,0.65338112,-0.75702913,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[8.097,53.046,-3.653],[0.00000000,0.65347022,-0.75695222,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.814,51.014,-5.000],[0.00000000,0.65354449,-0.75688810,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.886,45.144,-5.000],[0.00000000,0.65375899,-0.75670284,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.474,37.832,-5.000],[0.00000000,0.65419316,-0.75632752,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.863,31.112,-5.000],[0.00000000,0.65470706,-0.75588271,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.052,24.982,-5.000],[0.00000000,0.65532494,-0.75534709,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.042,19.443,-5.000],[0.00000000,0.65608200,-0.75468961,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.099,16.521,-5.000],[0.00000000,0.65647605,-0.75434687,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[21.832,14.495,-3.653],[0.00000000,0.65674920,-0.75410907,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,0.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,5.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,6.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.827,9.001,15.000],[0.00000000,0.65699787,-0.75389243,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_387()
    MoveL [[29.677,0.100,6.000],[0.00000000,0.63013072,-0.77648907,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.677,0.100,5.000],[0.00000000,0.63013072,-0.77648907,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.677,0.100,0.000],[0.00000000,0.63013072,-0.77648907,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.273,1.517,-0.921],[0.00000000,0.62134707,-0.78353546,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[28.678,4.022,-2.530],[0.00000000,0.60568050,-0.79570794,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.897,7.896,-5.000],[0.00000000,0.59589312,-0.80306375,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[27.555,9.598,-5.000],[0.00000000,0.59156527,-0.80625711,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[26.515,15.937,-5.000],[0.00000000,0.57848414,-0.81569363,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.554,23.048,-5.000],[0.00000000,0.56801047,-0.82302133,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.672,30.935,-5.000],[0.00000000,0.55944651,-0.82886646,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.065,37.455,-5.000],[0.00000000,0.55525602,-0.83167948,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.865,39.601,-3.653],[0.00000000,0.55387402,-0.83260049,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,0.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,5.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,6.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[23.371,45.425,15.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_388()
    MoveL [[35.786,0.100,6.000],[0.00000000,0.64358180,-0.76537734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.786,0.100,5.000],[0.00000000,0.64358180,-0.76537734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[35.786,0.100,0.000],[0.00000000,0.64358180,-0.76537734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[35.673,0.451,-0.231],[0.00000000,0.64358180,-0.76537734,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[35.559,0.803,-0.462],[0.00000000,0.63349388,-0.77374770,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[35.464,1.160,-0.693],[0.00000000,0.62329712,-0.78198511,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_22, tBrush \WObj:=wCanvas;
    MoveL [[34.985,2.953,-1.852],[0.00000000,0.61789981,-0.78625684,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.426,5.312,-3.368],[0.00000000,0.60566251,-0.79572163,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.910,7.872,-5.000],[0.00000000,0.59891543,-0.80081228,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.351,10.650,-5.000],[0.00000000,0.59154707,-0.80627046,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.341,16.804,-5.000],[0.00000000,0.57847533,-0.81569988,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.401,23.766,-5.000],[0.00000000,0.56800588,-0.82302450,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.532,31.533,-5.000],[0.00000000,0.55944397,-0.82886817,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.934,37.953,-5.000],[0.00000000,0.55527080,-0.83166961,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.735,40.099,-3.653],[0.00000000,0.55387309,-0.83260110,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,0.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,5.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,6.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[29.241,45.923,15.000],[0.00000000,0.55217861,-0.83372585,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_389()
    MoveL [[5.233,34.163,6.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.233,34.163,5.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[5.233,34.163,0.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[10.818,32.439,-3.653],[0.00000000,0.92587023,-0.37784165,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.890,31.845,-5.000],[0.00000000,0.92673841,-0.37570723,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.448,28.526,-5.000],[0.00000000,0.93149271,-0.36375998,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.817,25.760,-5.000],[0.00000000,0.93617728,-0.35152824,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.911,25.251,-3.653],[0.00000000,0.93702261,-0.34926871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,0.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,5.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,6.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.618,23.989,15.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_390()
    MoveL [[3.496,28.534,6.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.496,28.534,5.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.496,28.534,0.000],[0.00000000,0.92399314,-0.38240904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.082,26.811,-3.653],[0.00000000,0.92587060,-0.37784076,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.153,26.216,-5.000],[0.00000000,0.92672468,-0.37574109,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.938,22.833,-5.000],[0.00000000,0.93149343,-0.36375815,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.545,20.009,-5.000],[0.00000000,0.93619250,-0.35148770,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[36.639,19.499,-3.653],[0.00000000,0.93702296,-0.34926776,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,0.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,5.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,6.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[42.347,18.238,15.000],[0.00000000,0.93885574,-0.34431077,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_391()
    MoveL [[126.314,5.273,6.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.314,5.273,5.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[126.314,5.273,0.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.134,10.272,-3.166],[0.00000000,0.57440152,-0.81857370,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.511,13.182,-5.000],[0.00000000,0.56744352,-0.82341232,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.155,18.157,-5.000],[0.00000000,0.55538490,-0.83159342,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[128.798,23.132,-5.000],[0.00000000,0.54310475,-0.83966495,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.274,26.208,-5.000],[0.00000000,0.53180461,-0.84686708,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[129.750,29.284,-5.000],[0.00000000,0.52035383,-0.85395075,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.226,32.360,-5.000],[0.00000000,0.50874829,-0.86091531,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[130.702,35.436,-5.000],[0.00000000,0.49698352,-0.86775998,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.238,38.374,-5.000],[0.00000000,0.48478099,-0.87463558,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[131.775,41.312,-5.000],[0.00000000,0.47240488,-0.88138166,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.311,44.250,-5.000],[0.00000000,0.45984954,-0.88799685,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.848,47.188,-5.000],[0.00000000,0.44710876,-0.89447960,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.446,49.989,-5.000],[0.00000000,0.43385754,-0.90098148,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.045,52.791,-5.000],[0.00000000,0.42040216,-0.90733788,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.643,55.592,-5.000],[0.00000000,0.40673454,-0.91354639,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.242,58.394,-5.000],[0.00000000,0.39284572,-0.91960439,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.038,61.602,-5.000],[0.00000000,0.37639292,-0.92646013,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.834,64.810,-5.000],[0.00000000,0.35959427,-0.93310876,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.362,66.935,-5.000],[0.00000000,0.34215295,-0.93964427,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.889,69.060,-5.000],[0.00000000,0.32447442,-0.94589447,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[138.126,69.781,-5.000],[0.00000000,0.32144711,-0.94692753,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[139.255,73.221,-2.737],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,0.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,5.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,6.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[140.620,77.382,15.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_392()
    MoveL [[130.164,3.141,6.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.164,3.141,5.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[130.164,3.141,0.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[131.225,9.600,-4.091],[0.00000000,0.56481937,-0.82521456,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[131.479,11.033,-5.000],[0.00000000,0.56017718,-0.82837282,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[132.471,16.638,-5.000],[0.00000000,0.54177169,-0.84052569,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.464,22.243,-5.000],[0.00000000,0.52296741,-0.85235268,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.081,25.254,-5.000],[0.00000000,0.51128499,-0.85941123,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[134.698,28.265,-5.000],[0.00000000,0.49945138,-0.86634192,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.315,31.275,-5.000],[0.00000000,0.48746255,-0.87314389,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.931,34.286,-5.000],[0.00000000,0.47531417,-0.87981614,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[136.605,37.148,-5.000],[0.00000000,0.46271226,-0.88650853,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.279,40.009,-5.000],[0.00000000,0.44993663,-0.89306048,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[137.953,42.870,-5.000],[0.00000000,0.43698177,-0.89947036,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.626,45.731,-5.000],[0.00000000,0.42384162,-0.90573632,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.357,48.443,-5.000],[0.00000000,0.41017591,-0.91200643,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.088,51.155,-5.000],[0.00000000,0.39630654,-0.91811825,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.818,53.866,-5.000],[0.00000000,0.38222561,-0.92406904,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.549,56.578,-5.000],[0.00000000,0.36792437,-0.92985572,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.337,59.139,-5.000],[0.00000000,0.35416261,-0.93518386,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.125,61.701,-5.000],[0.00000000,0.34016873,-0.94036442,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.912,64.263,-5.000],[0.00000000,0.32593023,-0.94539383,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.700,66.825,-5.000],[0.00000000,0.31143308,-0.95026809,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.735,69.978,-5.000],[0.00000000,0.31012283,-0.95069650,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,0.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,5.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,6.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.229,77.579,15.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_393()
    MoveL [[134.495,3.930,6.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.495,3.930,5.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.495,3.930,0.000],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[134.905,6.429,-1.583],[0.00000000,0.56740290,-0.82344032,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.316,8.928,-3.166],[0.00000000,0.55498679,-0.83185916,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[135.875,11.398,-4.749],[0.00000000,0.53578878,-0.84435205,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[135.964,11.791,-5.000],[0.00000000,0.53448508,-0.84517791,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[137.047,16.572,-5.000],[0.00000000,0.51844236,-0.85511257,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.130,21.353,-5.000],[0.00000000,0.50210938,-0.86480412,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.888,24.299,-5.000],[0.00000000,0.49000509,-0.87171957,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[139.646,27.245,-5.000],[0.00000000,0.47774886,-0.87849646,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.403,30.191,-5.000],[0.00000000,0.46533679,-0.88513370,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.161,33.137,-5.000],[0.00000000,0.45276469,-0.89163004,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[141.972,35.922,-5.000],[0.00000000,0.43971161,-0.89813902,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[142.783,38.706,-5.000],[0.00000000,0.42648445,-0.90449489,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.594,41.491,-5.000],[0.00000000,0.41307789,-0.91069570,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.405,44.275,-5.000],[0.00000000,0.39948605,-0.91673927,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[145.268,46.897,-5.000],[0.00000000,0.38533810,-0.92277546,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.131,49.518,-5.000],[0.00000000,0.37098676,-0.92863816,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[146.994,52.140,-5.000],[0.00000000,0.35642441,-0.93432416,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[147.857,54.761,-5.000],[0.00000000,0.34164255,-0.93982997,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[149.684,59.676,-5.000],[0.00000000,0.32009678,-0.94738485,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[151.511,64.590,-5.000],[0.00000000,0.29770060,-0.95465929,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[151.748,65.311,-5.000],[0.00000000,0.29850421,-0.95440832,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,0.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,5.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,6.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[154.242,72.912,15.000],[0.00000000,0.30696158,-0.95172191,0.00000000],[0,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_394()
    MoveL [[132.252,108.353,6.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.252,108.353,5.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.252,108.353,0.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[129.728,108.142,-1.583],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.204,107.931,-3.166],[0.00000000,0.07395732,0.99726141,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[124.672,107.872,-4.749],[0.00000000,0.09983901,0.99500360,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[124.270,107.863,-5.000],[0.00000000,0.10147054,0.99483854,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[117.937,107.717,-5.000],[0.00000000,0.12732449,0.99186112,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[113.609,107.591,-5.000],[0.00000000,0.14585975,0.98930528,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.280,107.464,-5.000],[0.00000000,0.16462116,0.98635687,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.254,107.318,-5.000],[0.00000000,0.18335817,0.98304617,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.227,107.172,-5.000],[0.00000000,0.20240597,0.97930170,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[97.500,107.005,-5.000],[0.00000000,0.22144012,0.97517397,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[93.773,106.838,-5.000],[0.00000000,0.24089747,0.97055057,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[90.341,106.649,-5.000],[0.00000000,0.26063647,0.96543702,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[86.908,106.460,-5.000],[0.00000000,0.25986144,0.96564591,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[86.158,106.344,-5.000],[0.00000000,0.25464172,0.96703547,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[83.511,105.936,-3.326],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,0.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,5.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,6.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[78.252,105.126,15.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_395()
    MoveL [[134.072,104.346,6.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.072,104.346,5.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[134.072,104.346,0.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[127.550,103.800,-4.091],[0.00000000,0.05767567,0.99833537,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[126.101,103.672,-5.000],[0.00000000,0.06333310,0.99799244,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[122.241,103.330,-5.000],[0.00000000,0.07847922,0.99691575,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[118.381,102.988,-5.000],[0.00000000,0.09375090,0.99559569,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.111,102.564,-5.000],[0.00000000,0.11114099,0.99380465,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[109.841,102.139,-5.000],[0.00000000,0.12877581,0.99167373,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[105.886,101.697,-5.000],[0.00000000,0.14622973,0.98925066,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[101.931,101.254,-5.000],[0.00000000,0.16401815,0.98645732,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[98.291,100.794,-5.000],[0.00000000,0.18160820,0.98337097,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[94.651,100.333,-5.000],[0.00000000,0.19965241,0.97986679,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[91.325,99.854,-5.000],[0.00000000,0.21879346,0.97577119,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[88.000,99.375,-5.000],[0.00000000,0.23854615,0.97113116,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[84.720,98.870,-5.000],[0.00000000,0.23784740,0.97130254,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,0.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,5.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,6.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[76.814,97.652,15.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_396()
    MoveL [[132.943,100.092,6.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.943,100.092,5.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[132.943,100.092,0.000],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[130.420,99.880,-1.583],[0.00000000,0.05888020,0.99826506,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.896,99.669,-3.166],[0.00000000,0.04122058,0.99915007,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[125.393,99.280,-4.749],[0.00000000,0.03451897,0.99940404,0.00000000],[0,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[124.996,99.218,-5.000],[0.00000000,0.03602982,0.99935072,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[118.824,98.259,-5.000],[0.00000000,0.05967505,0.99821786,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[114.613,97.537,-5.000],[0.00000000,0.07579080,0.99712374,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[110.402,96.814,-5.000],[0.00000000,0.09216660,0.99574360,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[106.519,96.076,-5.000],[0.00000000,0.10814493,0.99413514,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[102.635,95.337,-5.000],[0.00000000,0.12447749,0.99222243,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[99.082,94.583,-5.000],[0.00000000,0.14032852,0.99010500,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[95.528,93.828,-5.000],[0.00000000,0.15665979,0.98765263,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[92.310,93.059,-5.000],[0.00000000,0.17304943,0.98491314,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[90.701,92.675,-5.000],[0.00000000,0.19461580,0.98087955,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[89.092,92.290,-5.000],[0.00000000,0.21627788,0.97633185,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[88.341,92.175,-5.000],[0.00000000,0.22084711,0.97530844,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[85.821,91.786,-3.406],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,0.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,5.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,6.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[80.435,90.957,15.000],[0.00000000,0.23616228,0.97171363,0.00000000],[-1,0,3,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_397()
    MoveL [[28.340,214.803,6.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.340,214.803,5.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[28.340,214.803,0.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[26.511,216.555,-1.583],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.682,218.307,-3.166],[0.00000000,0.89341169,-0.44923886,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.740,219.932,-4.749],[0.00000000,0.89406161,-0.44794402,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[22.432,220.191,-5.000],[0.00000000,0.89239907,-0.45124706,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[21.030,221.365,-5.000],[0.00000000,0.88466792,-0.46622170,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_91, tBrush \WObj:=wCanvas;
    MoveL [[19.627,222.539,-5.000],[0.00000000,0.87665373,-0.48112185,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[18.315,223.755,-5.000],[0.00000000,0.86883218,-0.49510670,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[17.004,224.972,-5.000],[0.00000000,0.86075468,-0.50902002,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[15.692,226.189,-5.000],[0.00000000,0.85241770,-0.52286142,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[14.380,227.405,-5.000],[0.00000000,0.84381734,-0.53663051,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[13.022,228.779,-5.000],[0.00000000,0.83542489,-0.54960463,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[11.663,230.153,-5.000],[0.00000000,0.82678290,-0.56252114,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[10.304,231.527,-5.000],[0.00000000,0.81788591,-0.57538043,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[8.945,232.901,-5.000],[0.00000000,0.80872789,-0.58818297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[7.139,234.868,-5.000],[0.00000000,0.79638066,-0.60479570,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.333,236.834,-5.000],[0.00000000,0.78356565,-0.62130900,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.321,239.025,-3.141],[0.00000000,0.76871306,-0.63959380,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[1.711,240.953,-1.570],[0.00000000,0.75647610,-0.65402133,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,0.000],[0.00000000,0.74382276,-0.66837691,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,5.000],[0.00000000,0.74382276,-0.66837691,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,6.000],[0.00000000,0.74382276,-0.66837691,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,242.882,15.000],[0.00000000,0.74382276,-0.66837691,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_398()
    MoveL [[32.276,216.772,6.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.276,216.772,5.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[32.276,216.772,0.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[27.550,221.300,-4.091],[0.00000000,0.88286237,-0.46963181,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[26.525,222.332,-5.000],[0.00000000,0.87667217,-0.48108826,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[24.799,224.070,-5.000],[0.00000000,0.86587069,-0.50026788,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.072,225.808,-5.000],[0.00000000,0.85458601,-0.51930988,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[21.907,227.089,-5.000],[0.00000000,0.84660630,-0.53221967,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[20.741,228.371,-5.000],[0.00000000,0.83839638,-0.54506102,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[19.575,229.652,-5.000],[0.00000000,0.82995255,-0.55783399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[18.409,230.933,-5.000],[0.00000000,0.82127074,-0.57053867,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_87, tBrush \WObj:=wCanvas;
    MoveL [[17.196,232.368,-5.000],[0.00000000,0.81278709,-0.58256086,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[15.984,233.803,-5.000],[0.00000000,0.80407454,-0.59452850,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[14.771,235.238,-5.000],[0.00000000,0.79512748,-0.60644232,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[13.559,236.673,-5.000],[0.00000000,0.78593975,-0.61830309,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[12.300,238.262,-5.000],[0.00000000,0.77715919,-0.62930405,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.041,239.851,-5.000],[0.00000000,0.76814730,-0.64027316,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.782,241.439,-5.000],[0.00000000,0.75889567,-0.65121223,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.522,243.028,-5.000],[0.00000000,0.74939501,-0.66212319,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[8.141,243.531,-5.000],[0.00000000,0.74695102,-0.66487906,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_32, tBrush \WObj:=wCanvas;
    MoveL [[5.720,246.715,-2.500],[0.00000000,0.73100151,-0.68237585,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,0.000],[0.00000000,0.71420678,-0.69993477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,5.000],[0.00000000,0.71420678,-0.69993477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,6.000],[0.00000000,0.71420678,-0.69993477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.300,249.900,15.000],[0.00000000,0.71420678,-0.69993477,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_399()
    MoveL [[34.075,220.789,6.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.075,220.789,5.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[34.075,220.789,0.000],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[32.246,222.541,-1.583],[0.00000000,0.88576331,-0.46413721,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[31.332,223.417,-2.374],[0.00000000,0.87852493,-0.47769649,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[30.418,224.293,-3.166],[0.00000000,0.87107901,-0.49114292,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[29.618,225.275,-3.957],[0.00000000,0.85928373,-0.51149923,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[28.818,226.256,-4.749],[0.00000000,0.84699714,-0.53159745,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[28.564,226.568,-5.000],[0.00000000,0.84509059,-0.53462313,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
    MoveL [[27.541,227.823,-5.000],[0.00000000,0.83728840,-0.54676150,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[26.518,229.078,-5.000],[0.00000000,0.82927869,-0.55883526,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[25.498,230.424,-5.000],[0.00000000,0.82126328,-0.57054940,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[24.477,231.769,-5.000],[0.00000000,0.81304482,-0.58220110,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[23.457,233.115,-5.000],[0.00000000,0.80461939,-0.59379090,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[22.437,234.460,-5.000],[0.00000000,0.79598271,-0.60531936,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_84, tBrush \WObj:=wCanvas;
    MoveL [[21.371,235.956,-5.000],[0.00000000,0.78751071,-0.61630097,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[20.305,237.452,-5.000],[0.00000000,0.77883138,-0.62723336,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[19.239,238.948,-5.000],[0.00000000,0.76993894,-0.63811757,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[18.173,240.444,-5.000],[0.00000000,0.76082706,-0.64895468,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[16.272,243.259,-5.000],[0.00000000,0.74640456,-0.66549248,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.998,245.145,-3.577],[0.00000000,0.73639645,-0.67655027,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.724,247.032,-2.154],[0.00000000,0.72609885,-0.68759033,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,0.000],[0.00000000,0.71193320,-0.70224720,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,5.000],[0.00000000,0.71193320,-0.70224720,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,6.000],[0.00000000,0.71193320,-0.70224720,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[11.812,249.900,15.000],[0.00000000,0.71193320,-0.70224720,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_400()
    MoveL [[16.164,249.900,6.000],[0.00000000,0.36323990,-0.93169565,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.164,249.900,5.000],[0.00000000,0.36323990,-0.93169565,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[16.164,249.900,0.000],[0.00000000,0.36323990,-0.93169565,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.884,249.113,-0.522],[0.00000000,0.36705276,-0.93020013,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_49, tBrush \WObj:=wCanvas;
    MoveL [[14.672,245.522,-2.891],[0.00000000,0.36163688,-0.93231903,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.467,242.370,-5.000],[0.00000000,0.34500131,-0.93860220,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[13.324,241.995,-5.000],[0.00000000,0.34301877,-0.93932855,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_2, tBrush \WObj:=wCanvas;
    MoveL [[11.840,238.534,-5.000],[0.00000000,0.32415899,-0.94600262,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.220,235.139,-5.000],[0.00000000,0.30512321,-0.95231288,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.465,231.811,-5.000],[0.00000000,0.28597976,-0.95823566,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.575,228.549,-5.000],[0.00000000,0.26679829,-0.96375239,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.640,225.497,-5.000],[0.00000000,0.24850046,-0.96863178,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[4.550,225.355,-4.895],[0.00000000,0.24764829,-0.96885000,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_1, tBrush \WObj:=wCanvas;
    MoveL [[2.390,222.229,-2.520],[0.00000000,0.23821408,-0.97121267,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,0.000],[0.00000000,0.23834984,-0.97117936,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,5.000],[0.00000000,0.23834984,-0.97117936,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,6.000],[0.00000000,0.23834984,-0.97117936,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,218.910,15.000],[0.00000000,0.23834984,-0.97117936,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_401()
    MoveL [[9.967,249.900,6.000],[0.00000000,0.36497999,-0.93101536,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.967,249.900,5.000],[0.00000000,0.36497999,-0.93101536,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[9.967,249.900,0.000],[0.00000000,0.36497999,-0.93101536,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[9.129,247.515,-1.580],[0.00000000,0.35868809,-0.93345747,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.864,244.208,-3.793],[0.00000000,0.34301961,-0.93932824,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[7.103,242.433,-5.000],[0.00000000,0.33271690,-0.94302676,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[6.474,240.963,-5.000],[0.00000000,0.32415936,-0.94600249,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[4.956,237.782,-5.000],[0.00000000,0.30512309,-0.95231292,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[4.078,236.117,-5.000],[0.00000000,0.29492281,-0.95552108,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_94, tBrush \WObj:=wCanvas;
    MoveL [[3.311,234.662,-3.972],[0.00000000,0.28597914,-0.95823584,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_97, tBrush \WObj:=wCanvas;
    MoveL [[1.538,231.604,-1.763],[0.00000000,0.27400500,-0.96172827,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,0.000],[0.00000000,0.27163319,-0.96240086,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,5.000],[0.00000000,0.27163319,-0.96240086,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,6.000],[0.00000000,0.27163319,-0.96240086,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,229.178,15.000],[0.00000000,0.27163319,-0.96240086,0.00000000],[-1,0,2,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[3.591,249.900,6.000],[0.00000000,0.62244176,-0.78266612,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.591,249.900,5.000],[0.00000000,0.62244176,-0.78266612,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[3.591,249.900,0.000],[0.00000000,0.62244176,-0.78266612,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[4.876,245.038,-3.143],[0.00000000,0.62506626,-0.78057170,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.674,242.176,-5.000],[0.00000000,0.62960986,-0.77691147,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[6.797,238.147,-5.000],[0.00000000,0.63596868,-0.77171486,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.787,232.032,-5.000],[0.00000000,0.65151355,-0.75863700,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.806,229.267,-5.000],[0.00000000,0.66430956,-0.74745757,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.839,226.699,-5.000],[0.00000000,0.67592170,-0.73697345,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.885,224.329,-5.000],[0.00000000,0.68880809,-0.72494373,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.943,222.157,-5.000],[0.00000000,0.70314124,-0.71105020,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[13.967,220.262,-5.000],[0.00000000,0.71849786,-0.69552917,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[14.008,220.186,-4.946],[0.00000000,0.71910776,-0.69489858,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_05, tBrush \WObj:=wCanvas;
    MoveL [[15.078,218.416,-3.653],[0.00000000,0.73205025,-0.68125064,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,0.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,5.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,6.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[18.236,213.498,15.000],[0.00000000,0.73660437,-0.67632389,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_404()
    MoveL [[0.100,179.033,6.000],[0.00000000,0.64043767,-0.76801015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,179.033,5.000],[0.00000000,0.64043767,-0.76801015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,179.033,0.000],[0.00000000,0.64043767,-0.76801015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[0.368,178.476,-0.386],[0.00000000,0.64043767,-0.76801015,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[0.637,177.919,-0.773],[0.00000000,0.65926632,-0.75190951,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[0.959,177.391,-1.159],[0.00000000,0.67769034,-0.73534740,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_36, tBrush \WObj:=wCanvas;
    MoveL [[3.209,173.706,-3.858],[0.00000000,0.68306157,-0.73036079,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[4.206,172.175,-5.000],[0.00000000,0.68707104,-0.72659025,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[5.885,169.598,-5.000],[0.00000000,0.69377274,-0.72019399,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[8.666,165.597,-5.000],[0.00000000,0.70448068,-0.70972317,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.550,161.701,-5.000],[0.00000000,0.71516038,-0.69896039,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.538,157.913,-5.000],[0.00000000,0.72578631,-0.68792023,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.629,154.233,-5.000],[0.00000000,0.73633263,-0.67661973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.824,150.661,-5.000],[0.00000000,0.74677360,-0.66507834,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.122,147.197,-5.000],[0.00000000,0.75708387,-0.65331769,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[27.522,143.843,-5.000],[0.00000000,0.76471453,-0.64436922,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[28.070,143.319,-5.000],[0.00000000,0.76493362,-0.64410912,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,0.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,5.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,6.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[33.853,137.791,15.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_405()
    MoveL [[0.100,194.300,6.000],[0.00000000,0.63874077,-0.76942201,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,194.300,5.000],[0.00000000,0.63874077,-0.76942201,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[0.100,194.300,0.000],[0.00000000,0.63874077,-0.76942201,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[2.172,189.950,-3.011],[0.00000000,0.64761307,-0.76196937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[3.673,187.144,-5.000],[0.00000000,0.65696605,-0.75392016,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[4.442,185.705,-5.000],[0.00000000,0.66172396,-0.74974756,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_82, tBrush \WObj:=wCanvas;
    MoveL [[6.808,181.565,-5.000],[0.00000000,0.67237035,-0.74021491,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[9.272,177.530,-5.000],[0.00000000,0.68306068,-0.73036163,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[11.833,173.600,-5.000],[0.00000000,0.69377192,-0.72019478,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.490,169.775,-5.000],[0.00000000,0.70447994,-0.70972390,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.245,166.054,-5.000],[0.00000000,0.71515975,-0.69896104,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.097,162.438,-5.000],[0.00000000,0.72578578,-0.68792079,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.046,158.928,-5.000],[0.00000000,0.73633221,-0.67662019,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.092,155.522,-5.000],[0.00000000,0.74677330,-0.66507867,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[29.235,152.221,-5.000],[0.00000000,0.75708370,-0.65331790,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[32.475,149.025,-5.000],[0.00000000,0.76471447,-0.64436929,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.874,146.732,-5.000],[0.00000000,0.76545540,-0.64348895,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,0.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,5.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,6.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[40.657,141.204,15.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_406()
    MoveL [[2.650,205.304,6.000],[0.00000000,0.64062057,-0.76785760,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.650,205.304,5.000],[0.00000000,0.64062057,-0.76785760,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[2.650,205.304,0.000],[0.00000000,0.64062057,-0.76785760,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[6.126,198.098,-5.000],[0.00000000,0.64301498,-0.76585360,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[6.456,197.415,-5.000],[0.00000000,0.64324182,-0.76566309,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.540,193.241,-5.000],[0.00000000,0.65114213,-0.75895582,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[10.715,189.174,-5.000],[0.00000000,0.66172286,-0.74974852,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[12.980,185.212,-5.000],[0.00000000,0.67236930,-0.74021586,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[15.335,181.354,-5.000],[0.00000000,0.68305970,-0.73036254,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[17.780,177.602,-5.000],[0.00000000,0.69377103,-0.72019564,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.315,173.953,-5.000],[0.00000000,0.70447914,-0.70972470,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.941,170.407,-5.000],[0.00000000,0.71515905,-0.69896176,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[25.656,166.964,-5.000],[0.00000000,0.72578519,-0.68792140,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.463,163.623,-5.000],[0.00000000,0.73633175,-0.67662068,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.360,160.383,-5.000],[0.00000000,0.74677297,-0.66507904,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[34.348,157.245,-5.000],[0.00000000,0.75708350,-0.65331813,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[37.428,154.207,-5.000],[0.00000000,0.76471440,-0.64436937,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[37.977,153.682,-5.000],[0.00000000,0.76493350,-0.64410926,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,0.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,5.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,6.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[43.760,148.154,15.000],[0.00000000,0.76723753,-0.64136306,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_407()
    MoveL [[1.084,178.207,6.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.084,178.207,5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[1.084,178.207,0.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[7.963,174.123,-5.000],[0.00000000,0.83331555,-0.55279761,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[8.616,173.736,-5.000],[0.00000000,0.83315687,-0.55303673,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[9.662,173.096,-5.000],[0.00000000,0.82766099,-0.56122837,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_61, tBrush \WObj:=wCanvas;
    MoveL [[10.702,172.422,-5.000],[0.00000000,0.81845762,-0.57456690,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_62, tBrush \WObj:=wCanvas;
    MoveL [[12.763,170.970,-5.000],[0.00000000,0.80553387,-0.59254973,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[14.799,169.377,-5.000],[0.00000000,0.79076005,-0.61212625,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[16.811,167.642,-5.000],[0.00000000,0.77610720,-0.63060100,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[18.798,165.760,-5.000],[0.00000000,0.76166502,-0.64797099,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[20.760,163.731,-5.000],[0.00000000,0.74750926,-0.66425138,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[22.696,161.553,-5.000],[0.00000000,0.73370154,-0.67947189,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[24.604,159.223,-5.000],[0.00000000,0.72028987,-0.69367320,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.484,156.742,-5.000],[0.00000000,0.70730973,-0.70690377,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.335,154.107,-5.000],[0.00000000,0.69478548,-0.71921703,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[30.154,151.318,-5.000],[0.00000000,0.68273181,-0.73066906,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.941,148.375,-5.000],[0.00000000,0.67394704,-0.73877966,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[32.325,147.720,-5.000],[0.00000000,0.67369909,-0.73900578,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,0.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,5.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,6.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[36.371,140.818,15.000],[0.00000000,0.67108095,-0.74138409,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
    MoveL [[8.402,190.535,6.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.402,190.535,5.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[8.402,190.535,0.000],[0.00000000,0.83498384,-0.55027446,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[15.281,186.452,-5.000],[0.00000000,0.83331707,-0.55279531,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[15.934,186.064,-5.000],[0.00000000,0.83315854,-0.55303421,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[17.303,185.227,-5.000],[0.00000000,0.82766448,-0.56122323,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_8, tBrush \WObj:=wCanvas;
    MoveL [[18.656,184.350,-5.000],[0.00000000,0.81846720,-0.57455325,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_81, tBrush \WObj:=wCanvas;
    MoveL [[21.313,182.478,-5.000],[0.00000000,0.80555013,-0.59252763,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[23.903,180.453,-5.000],[0.00000000,0.79077712,-0.61210420,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[26.427,178.275,-5.000],[0.00000000,0.77612449,-0.63057972,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[28.884,175.949,-5.000],[0.00000000,0.76168204,-0.64795098,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[31.276,173.475,-5.000],[0.00000000,0.74752562,-0.66423297,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[33.604,170.856,-5.000],[0.00000000,0.73371696,-0.67945524,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[35.867,168.094,-5.000],[0.00000000,0.72030415,-0.69365837,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[38.068,165.188,-5.000],[0.00000000,0.70732279,-0.70689070,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[40.208,162.141,-5.000],[0.00000000,0.69479729,-0.71920563,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[42.288,158.954,-5.000],[0.00000000,0.68274238,-0.73065918,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[44.309,155.625,-5.000],[0.00000000,0.67395204,-0.73877510,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[44.693,154.970,-5.000],[0.00000000,0.67370365,-0.73900162,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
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
    MoveL [[178.084,67.211,6.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.084,67.211,5.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[178.084,67.211,0.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[174.211,61.100,-4.522],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_45, tBrush \WObj:=wCanvas;
    MoveL [[173.801,60.453,-5.000],[0.00000000,0.97996344,0.19917746,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[173.395,59.812,-5.000],[0.00000000,0.97744236,0.21120236,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[173.053,59.131,-5.000],[0.00000000,0.97363502,0.22811149,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[172.710,58.450,-5.000],[0.00000000,0.96954384,0.24491783,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_38, tBrush \WObj:=wCanvas;
    MoveL [[172.025,57.089,-5.000],[0.00000000,0.96533883,0.26099990,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_76, tBrush \WObj:=wCanvas;
    MoveL [[171.355,55.662,-5.000],[0.00000000,0.96059277,0.27795960,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[170.685,54.235,-5.000],[0.00000000,0.95558388,0.29471926,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[170.035,52.709,-5.000],[0.00000000,0.95127422,0.30834616,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[169.385,51.183,-5.000],[0.00000000,0.94680384,0.32181128,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[168.735,49.657,-5.000],[0.00000000,0.94217565,0.33511946,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[168.084,48.130,-5.000],[0.00000000,0.93739236,0.34827513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_83, tBrush \WObj:=wCanvas;
    MoveL [[167.456,46.468,-5.000],[0.00000000,0.93249023,0.36119520,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[166.827,44.806,-5.000],[0.00000000,0.92744024,0.37397139,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[166.198,43.144,-5.000],[0.00000000,0.92224452,0.38660709,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[165.570,41.481,-5.000],[0.00000000,0.91690506,0.39910539,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_89, tBrush \WObj:=wCanvas;
    MoveL [[164.348,37.878,-5.000],[0.00000000,0.90641952,0.42237857,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.126,34.274,-5.000],[0.00000000,0.89544801,0.44516611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[161.934,30.386,-5.000],[0.00000000,0.88454130,0.46646189,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.742,26.497,-5.000],[0.00000000,0.87321571,0.48733389,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[159.200,20.969,-5.000],[0.00000000,0.86385963,0.50373260,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[158.411,18.142,-3.166],[0.00000000,0.85900154,0.51197301,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,0.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,5.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,6.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[156.832,13.329,15.000],[0.00000000,0.86469625,0.50229513,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_416()
    MoveL [[185.509,65.535,6.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.509,65.535,5.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[185.509,65.535,0.000],[0.00000000,0.98235595,0.18702081,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[181.226,58.778,-5.000],[0.00000000,0.98182264,0.18980067,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.450,55.975,-5.000],[0.00000000,0.98159913,0.19095328,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[178.715,54.773,-5.000],[0.00000000,0.97848079,0.20633792,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[177.980,53.571,-5.000],[0.00000000,0.97515161,0.22153855,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_7, tBrush \WObj:=wCanvas;
    MoveL [[177.249,52.291,-5.000],[0.00000000,0.97089678,0.23949832,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[176.518,51.012,-5.000],[0.00000000,0.96634185,0.25726141,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_74, tBrush \WObj:=wCanvas;
    MoveL [[175.794,49.615,-5.000],[0.00000000,0.96241227,0.27159276,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[175.069,48.218,-5.000],[0.00000000,0.95829998,0.28576413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[174.344,46.822,-5.000],[0.00000000,0.95400837,0.29977997,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[173.619,45.425,-5.000],[0.00000000,0.94954055,0.31364430,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_79, tBrush \WObj:=wCanvas;
    MoveL [[172.903,43.873,-5.000],[0.00000000,0.94491756,0.32730841,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[172.186,42.320,-5.000],[0.00000000,0.94012549,0.34082849,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[171.470,40.768,-5.000],[0.00000000,0.93516684,0.35420755,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[170.753,39.216,-5.000],[0.00000000,0.93004394,0.36744833,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_85, tBrush \WObj:=wCanvas;
    MoveL [[170.045,37.508,-5.000],[0.00000000,0.92505486,0.37983353,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[169.336,35.800,-5.000],[0.00000000,0.91992541,0.39209341,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[168.628,34.092,-5.000],[0.00000000,0.91465722,0.40423035,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[167.919,32.383,-5.000],[0.00000000,0.90925179,0.41624653,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_92, tBrush \WObj:=wCanvas;
    MoveL [[166.519,28.656,-5.000],[0.00000000,0.89858818,0.43879298,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[165.118,24.928,-5.000],[0.00000000,0.88744835,0.46090718,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[163.970,21.577,-5.000],[0.00000000,0.87886994,0.47706145,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[162.822,18.226,-5.000],[0.00000000,0.87004381,0.49297441,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
    MoveL [[162.350,16.850,-4.091],[0.00000000,0.86634751,0.49944169,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_86, tBrush \WObj:=wCanvas;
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
    MoveL [[183.143,48.921,-5.000],[0.00000000,0.98076542,0.19519016,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[182.351,47.788,-5.000],[0.00000000,0.97668546,0.21467536,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_69, tBrush \WObj:=wCanvas;
    MoveL [[181.552,46.521,-5.000],[0.00000000,0.97326961,0.22966554,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[180.753,45.254,-5.000],[0.00000000,0.96964923,0.24450024,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.953,43.987,-5.000],[0.00000000,0.96561075,0.25999207,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[179.154,42.720,-5.000],[0.00000000,0.96135004,0.27532909,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[178.424,41.412,-5.000],[0.00000000,0.95711461,0.28970956,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[177.695,40.103,-5.000],[0.00000000,0.95268440,0.30396125,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_75, tBrush \WObj:=wCanvas;
    MoveL [[176.816,38.527,-5.000],[0.00000000,0.94786348,0.31867667,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[175.936,36.950,-5.000],[0.00000000,0.94284378,0.33323506,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[175.130,35.336,-5.000],[0.00000000,0.93805322,0.34649122,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[174.325,33.722,-5.000],[0.00000000,0.93309880,0.35962011,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[173.519,32.107,-5.000],[0.00000000,0.92798253,0.37262371,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[172.713,30.493,-5.000],[0.00000000,0.92270624,0.38550381,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_9, tBrush \WObj:=wCanvas;
    MoveL [[171.908,28.710,-5.000],[0.00000000,0.91756733,0.39758043,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[171.104,26.926,-5.000],[0.00000000,0.91229004,0.40954472,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_98, tBrush \WObj:=wCanvas;
    MoveL [[169.495,23.359,-5.000],[0.00000000,0.90132535,0.43314271,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[168.449,20.816,-5.000],[0.00000000,0.89478399,0.44649929,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[167.404,18.273,-5.000],[0.00000000,0.88807213,0.45970413,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_24, tBrush \WObj:=wCanvas;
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
    MoveL [[155.352,14.862,-3.653],[0.00000000,0.98827358,0.15269361,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[156.851,16.410,-5.000],[0.00000000,0.98794587,0.15479977,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[164.746,24.561,-5.000],[0.00000000,0.98614622,0.16587837,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[174.193,35.020,-5.000],[0.00000000,0.98324101,0.18231050,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[183.695,46.240,-5.000],[0.00000000,0.98033498,0.19734062,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[191.909,56.535,-5.000],[0.00000000,0.97846685,0.20640404,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[193.253,58.220,-3.653],[0.00000000,0.97815320,0.20788533,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,0.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,5.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,6.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.834,62.839,15.000],[0.00000000,0.97743224,0.21124919,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_419()
    MoveL [[147.054,14.916,6.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.054,14.916,5.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[147.054,14.916,0.000],[0.00000000,0.98897276,0.14809752,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[151.198,19.038,-3.653],[0.00000000,0.98827333,0.15269521,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[152.697,20.586,-5.000],[0.00000000,0.98794026,0.15483553,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[160.443,28.583,-5.000],[0.00000000,0.98614574,0.16588121,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[169.758,38.897,-5.000],[0.00000000,0.98324059,0.18231274,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[179.143,49.979,-5.000],[0.00000000,0.98033463,0.19734239,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[187.254,60.145,-5.000],[0.00000000,0.97847007,0.20638878,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[188.597,61.830,-3.653],[0.00000000,0.97815304,0.20788611,0.00000000],[0,0,0,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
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
    MoveL [[200.613,81.168,-5.000],[0.00000000,0.94316583,-0.33232246,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.100,80.616,-5.000],[0.00000000,0.94600580,-0.32414971,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[207.438,80.009,-5.000],[0.00000000,0.94913324,-0.31487472,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[210.628,79.346,-5.000],[0.00000000,0.95173495,-0.30692113,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[213.672,78.627,-5.000],[0.00000000,0.95383348,-0.30033595,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.570,77.852,-5.000],[0.00000000,0.95544123,-0.29518141,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[219.324,77.022,-5.000],[0.00000000,0.95656065,-0.29153340,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.661,76.228,-5.000],[0.00000000,0.95712184,-0.28968567,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_17, tBrush \WObj:=wCanvas;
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
    MoveL [[249.900,50.970,6.000],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,50.970,5.000],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[249.900,50.970,0.000],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[249.297,51.567,-0.530],[0.00000000,0.80639414,-0.59137847,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.694,52.163,-1.060],[0.00000000,0.81781939,-0.57547498,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[248.046,52.711,-1.590],[0.00000000,0.82893103,-0.55935082,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[245.272,55.056,-3.861],[0.00000000,0.83411215,-0.55159490,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[243.837,56.180,-5.000],[0.00000000,0.83813712,-0.54545959,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[241.687,57.863,-5.000],[0.00000000,0.84408330,-0.53621206,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[237.942,60.585,-5.000],[0.00000000,0.85343177,-0.52120458,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[234.035,63.222,-5.000],[0.00000000,0.86217994,-0.50660216,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[229.968,65.773,-5.000],[0.00000000,0.87035356,-0.49242734,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[225.740,68.240,-5.000],[0.00000000,0.87798067,-0.47869608,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[221.352,70.623,-5.000],[0.00000000,0.88509075,-0.46541848,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[216.805,72.922,-5.000],[0.00000000,0.89171394,-0.45259944,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[212.097,75.137,-5.000],[0.00000000,0.89931301,-0.43730551,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[204.187,78.478,-5.000],[0.00000000,0.90494809,-0.42552198,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[202.202,79.316,-3.653],[0.00000000,0.90633814,-0.42255316,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,0.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,5.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,6.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[196.762,81.454,15.000],[0.00000000,0.90899061,-0.41681659,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_425()
    MoveL [[112.413,103.784,6.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.413,103.784,5.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[112.413,103.784,0.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[115.498,98.820,-3.653],[0.00000000,0.73524751,-0.67779871,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[116.675,97.015,-5.000],[0.00000000,0.73748925,-0.67535887,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.307,89.903,-5.000],[0.00000000,0.74623939,-0.66567768,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[127.357,81.458,-5.000],[0.00000000,0.76112093,-0.64861000,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[133.647,73.485,-5.000],[0.00000000,0.77630102,-0.63036237,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.763,67.611,-5.000],[0.00000000,0.78530690,-0.61910668,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[140.178,65.986,-3.653],[0.00000000,0.78776950,-0.61597014,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,0.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,5.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,6.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[144.126,61.675,15.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
  ENDPROC
  PROC Stroke_426()
    MoveL [[117.416,106.894,6.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.416,106.894,5.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[117.416,106.894,0.000],[0.00000000,0.73163371,-0.68169797,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, fine, tBrush \WObj:=wCanvas;
    MoveL [[120.502,101.930,-3.653],[0.00000000,0.73524638,-0.67779994,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[121.678,100.124,-5.000],[0.00000000,0.73754253,-0.67530069,0.00000000],[-1,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[126.172,93.225,-5.000],[0.00000000,0.74623708,-0.66568027,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[132.066,84.997,-5.000],[0.00000000,0.76111854,-0.64861280,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[138.182,77.244,-5.000],[0.00000000,0.77629861,-0.63036534,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[143.107,71.589,-5.000],[0.00000000,0.78523070,-0.61920331,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[144.522,69.964,-3.653],[0.00000000,0.78776831,-0.61597166,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, z1, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,0.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vPaint, fine, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,5.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v3, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,6.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach_v2, zB0_5, tBrush \WObj:=wCanvas;
    MoveL [[148.470,65.654,15.000],[0.00000000,0.79161272,-0.61102315,0.00000000],[0,0,1,0],[9E9,9E9,9E9,9E9,9E9,9E9]], vApproach, fine, tBrush \WObj:=wCanvas;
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
ENDMODULE
