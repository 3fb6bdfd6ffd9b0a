decoder:
  product: cupsoup
  num_classes: 7
  architecture: crop
  diameter_m: 0.115974
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [8, 16, 32, 64, 128]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.0003, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 2040
train_time_s: 4643.4
commands: [c2f_train_decoder --product cupsoup --out /work/main/runs/cupsoup_crop --budget-min 55 --eval-every-s
    300 --threads 1, c2f_train_decoder --product cupsoup --out runs/cupsoup_crop2 --resume runs/cupsoup_crop.pt
    --budget-min 25 --lr 3e-4 --threads 1]
history:
- step: 172
  train_time_s: 301.6
  eval:
  - {level_px: 20, silhouette_iou: 0.8730675345809601, face_iou: 0.41078359693192734}
  - {level_px: 40, silhouette_iou: 0.8850846123573396, face_iou: 0.41501270376029636}
  - {level_px: 80, silhouette_iou: 0.9014577259475218, face_iou: 0.4115758002424827}
  - {level_px: 160, silhouette_iou: 0.903896324519785, face_iou: 0.3226073062190958}
  - {level_px: 320, silhouette_iou: 0.9002572842088811, face_iou: 0.3199303404497722}
- step: 324
  train_time_s: 603.0
  eval:
  - {level_px: 20, silhouette_iou: 0.9305111821086262, face_iou: 0.7573410423833277}
  - {level_px: 40, silhouette_iou: 0.9358424336973479, face_iou: 0.754209317523665}
  - {level_px: 80, silhouette_iou: 0.9344103705136887, face_iou: 0.7284734298771572}
  - {level_px: 160, silhouette_iou: 0.9394016565406678, face_iou: 0.7242895362949655}
  - {level_px: 320, silhouette_iou: 0.9390338242775054, face_iou: 0.7252330077264428}
- step: 451
  train_time_s: 903.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9524200164068909, face_iou: 0.831703660489089}
  - {level_px: 40, silhouette_iou: 0.9493645750595711, face_iou: 0.8054058191828776}
  - {level_px: 80, silhouette_iou: 0.9506827782689852, face_iou: 0.7904487653458444}
  - {level_px: 160, silhouette_iou: 0.9530321850672111, face_iou: 0.7898802315148701}
  - {level_px: 320, silhouette_iou: 0.9500546990940367, face_iou: 0.7893136741890167}
- step: 633
  train_time_s: 1203.2
  eval:
  - {level_px: 20, silhouette_iou: 0.963474025974026, face_iou: 0.8825777341526156}
  - {level_px: 40, silhouette_iou: 0.9601105845181674, face_iou: 0.8596155309704315}
  - {level_px: 80, silhouette_iou: 0.9625164722534043, face_iou: 0.8507381710927332}
  - {level_px: 160, silhouette_iou: 0.9612225499037267, face_iou: 0.8440172947751109}
  - {level_px: 320, silhouette_iou: 0.9612279480739553, face_iou: 0.8441745602068472}
- step: 811
  train_time_s: 1504.8
  eval:
  - {level_px: 20, silhouette_iou: 0.9649837133550488, face_iou: 0.8710067749506719}
  - {level_px: 40, silhouette_iou: 0.9719256623171214, face_iou: 0.8858016136208642}
  - {level_px: 80, silhouette_iou: 0.9727041066353034, face_iou: 0.8645200318917152}
  - {level_px: 160, silhouette_iou: 0.9696203150395327, face_iou: 0.85541709544805}
  - {level_px: 320, silhouette_iou: 0.9725333835783793, face_iou: 0.856606088498455}
- step: 958
  train_time_s: 1806.0
  eval:
  - {level_px: 20, silhouette_iou: 0.9720853858784894, face_iou: 0.8999345943148715}
  - {level_px: 40, silhouette_iou: 0.975293883243674, face_iou: 0.9185445026520721}
  - {level_px: 80, silhouette_iou: 0.9773266152934202, face_iou: 0.8980664824233154}
  - {level_px: 160, silhouette_iou: 0.9779506172839506, face_iou: 0.8963793511762544}
  - {level_px: 320, silhouette_iou: 0.9762549385929987, face_iou: 0.8956605605118355}
- step: 1081
  train_time_s: 2106.4
  eval:
  - {level_px: 20, silhouette_iou: 0.9713349713349714, face_iou: 0.9002202593817502}
  - {level_px: 40, silhouette_iou: 0.9777203103242491, face_iou: 0.9242035999794895}
  - {level_px: 80, silhouette_iou: 0.9790774380938315, face_iou: 0.9153249423337737}
  - {level_px: 160, silhouette_iou: 0.9776505424565973, face_iou: 0.9086625686887828}
  - {level_px: 320, silhouette_iou: 0.9792210568100276, face_iou: 0.9131910530471431}
- step: 1189
  train_time_s: 2406.5
  eval:
  - {level_px: 20, silhouette_iou: 0.9763458401305057, face_iou: 0.9367559513418545}
  - {level_px: 40, silhouette_iou: 0.9818977521384523, face_iou: 0.9422542965843396}
  - {level_px: 80, silhouette_iou: 0.9815872390705002, face_iou: 0.9320887467607015}
  - {level_px: 160, silhouette_iou: 0.9804336329984136, face_iou: 0.9265974815896013}
  - {level_px: 320, silhouette_iou: 0.9836214016947598, face_iou: 0.9326636018972723}
- step: 1291
  train_time_s: 2708.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9771428571428571, face_iou: 0.9398603264759098}
  - {level_px: 40, silhouette_iou: 0.9830946698488464, face_iou: 0.9425703892312388}
  - {level_px: 80, silhouette_iou: 0.9830725322310796, face_iou: 0.9368764148910816}
  - {level_px: 160, silhouette_iou: 0.9794407894736842, face_iou: 0.928200648690014}
  - {level_px: 320, silhouette_iou: 0.9847076764163888, face_iou: 0.9385903954102172}
- step: 1390
  train_time_s: 3010.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9771054783319706, face_iou: 0.9446305605432658}
  - {level_px: 40, silhouette_iou: 0.9836620840804942, face_iou: 0.9463481561610015}
  - {level_px: 80, silhouette_iou: 0.9840729783037475, face_iou: 0.9395997929332257}
  - {level_px: 160, silhouette_iou: 0.9817564074156141, face_iou: 0.9316186429807006}
  - {level_px: 320, silhouette_iou: 0.9855802215034793, face_iou: 0.9412241239109317}
- step: 1448
  train_time_s: 3176.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9771428571428571, face_iou: 0.9417872136617357}
  - {level_px: 40, silhouette_iou: 0.9850418827283606, face_iou: 0.947503802531156}
  - {level_px: 80, silhouette_iou: 0.9836420969649192, face_iou: 0.9388301781689913}
  - {level_px: 160, silhouette_iou: 0.9811244189764148, face_iou: 0.933755915256589}
  - {level_px: 320, silhouette_iou: 0.98565123439786, face_iou: 0.9427820104689523}
- step: 1572
  train_time_s: 3477.4
  eval:
  - {level_px: 20, silhouette_iou: 0.9730392156862745, face_iou: 0.9213971550227843}
  - {level_px: 40, silhouette_iou: 0.979535068547586, face_iou: 0.926302594709577}
  - {level_px: 80, silhouette_iou: 0.9815670467951239, face_iou: 0.9151897116200409}
  - {level_px: 160, silhouette_iou: 0.9780687237198583, face_iou: 0.9103284398233981}
  - {level_px: 320, silhouette_iou: 0.9819734895285163, face_iou: 0.9144444678922659}
- step: 1697
  train_time_s: 3777.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9778688524590164, face_iou: 0.9334762754118154}
  - {level_px: 40, silhouette_iou: 0.9832535885167464, face_iou: 0.9421375090091981}
  - {level_px: 80, silhouette_iou: 0.9841700364927508, face_iou: 0.9290374175593081}
  - {level_px: 160, silhouette_iou: 0.9811580825795335, face_iou: 0.9269389850748505}
  - {level_px: 320, silhouette_iou: 0.9843470222918727, face_iou: 0.9294281048799706}
- step: 1817
  train_time_s: 4078.9
  eval:
  - {level_px: 20, silhouette_iou: 0.980327868852459, face_iou: 0.9432005931574122}
  - {level_px: 40, silhouette_iou: 0.9852442671984047, face_iou: 0.9528359940263084}
  - {level_px: 80, silhouette_iou: 0.9855880756132471, face_iou: 0.9452127001018918}
  - {level_px: 160, silhouette_iou: 0.9837345237508015, face_iou: 0.9362021456229995}
  - {level_px: 320, silhouette_iou: 0.9862435808998237, face_iou: 0.9439863997720496}
- step: 1936
  train_time_s: 4380.1
  eval:
  - {level_px: 20, silhouette_iou: 0.9811320754716981, face_iou: 0.9451411122066746}
  - {level_px: 40, silhouette_iou: 0.9846399361659685, face_iou: 0.9452459102274994}
  - {level_px: 80, silhouette_iou: 0.9854850654159467, face_iou: 0.9468059654477319}
  - {level_px: 160, silhouette_iou: 0.9838576414152002, face_iou: 0.9422933159943051}
  - {level_px: 320, silhouette_iou: 0.9869753802170566, face_iou: 0.9468467921408301}
- step: 2040
  train_time_s: 4643.4
  eval:
  - {level_px: 20, silhouette_iou: 0.9811475409836066, face_iou: 0.9479489282371892}
  - {level_px: 40, silhouette_iou: 0.985839648982848, face_iou: 0.951257836321747}
  - {level_px: 80, silhouette_iou: 0.9859467455621301, face_iou: 0.9482940841068243}
  - {level_px: 160, silhouette_iou: 0.9831785828633353, face_iou: 0.9422253085462899}
  - {level_px: 320, silhouette_iou: 0.9876438005965061, face_iou: 0.9518851081800158}
