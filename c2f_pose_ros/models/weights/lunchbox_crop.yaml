decoder:
  product: lunchbox
  num_classes: 6
  architecture: crop
  diameter_m: 0.24642
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [16, 32, 64, 128, 256]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [144, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.0005, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 2128
train_time_s: 3210.5
commands: [c2f_train_decoder --product lunchbox --out /work/main/runs/lunchbox_crop --budget-min 22 --eval-every-s
    330, c2f_train_decoder --resume /work/main/runs/lunchbox_crop.pt --out /work/main/runs/lunchbox_crop
    --budget-min 33 --lr 5e-4]
history:
- step: 179
  train_time_s: 331.2
  eval:
  - {level_px: 20, silhouette_iou: 0.8846584546472565, face_iou: 0.4154962980410926}
  - {level_px: 40, silhouette_iou: 0.8780959752321982, face_iou: 0.4113045969700052}
  - {level_px: 80, silhouette_iou: 0.8730246896436804, face_iou: 0.4099963887728079}
  - {level_px: 160, silhouette_iou: 0.8699864788421474, face_iou: 0.3470005154556889}
  - {level_px: 320, silhouette_iou: 0.869147751870864, face_iou: 0.34773901731919943}
- step: 326
  train_time_s: 663.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9225208945109555, face_iou: 0.5395645788083284}
  - {level_px: 40, silhouette_iou: 0.9274405594405595, face_iou: 0.5199302950426272}
  - {level_px: 80, silhouette_iou: 0.9268889354861257, face_iou: 0.5048354713559997}
  - {level_px: 160, silhouette_iou: 0.9263888743368642, face_iou: 0.499293698362029}
  - {level_px: 320, silhouette_iou: 0.9255131327187337, face_iou: 0.4966302985662493}
- step: 462
  train_time_s: 994.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9448244414044688, face_iou: 0.67840515150478}
  - {level_px: 40, silhouette_iou: 0.9452817455854234, face_iou: 0.6646160684780507}
  - {level_px: 80, silhouette_iou: 0.9441664914862308, face_iou: 0.6556333141854963}
  - {level_px: 160, silhouette_iou: 0.944552143841211, face_iou: 0.6527871658838214}
  - {level_px: 320, silhouette_iou: 0.9445341930571249, face_iou: 0.6507493834598148}
- step: 852
  train_time_s: 1575.7
  eval:
  - {level_px: 20, silhouette_iou: 0.9373800383877159, face_iou: 0.7571793657792507}
  - {level_px: 40, silhouette_iou: 0.9408206831119544, face_iou: 0.7564085638744297}
  - {level_px: 80, silhouette_iou: 0.9371778159625526, face_iou: 0.753006097210165}
  - {level_px: 160, silhouette_iou: 0.9383283422777003, face_iou: 0.7539494645912568}
  - {level_px: 320, silhouette_iou: 0.9366437866503822, face_iou: 0.7501037110188284}
- step: 1054
  train_time_s: 1876.0
  eval:
  - {level_px: 20, silhouette_iou: 0.9456625357483317, face_iou: 0.779885849380373}
  - {level_px: 40, silhouette_iou: 0.9487919858573954, face_iou: 0.7727334121447573}
  - {level_px: 80, silhouette_iou: 0.9473352485928705, face_iou: 0.7725969062356234}
  - {level_px: 160, silhouette_iou: 0.9469130139625341, face_iou: 0.7713870360366263}
  - {level_px: 320, silhouette_iou: 0.9478557143915266, face_iou: 0.7742017887526143}
- step: 1232
  train_time_s: 2175.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9610923151280812, face_iou: 0.8408669443843738}
  - {level_px: 40, silhouette_iou: 0.9573290483842171, face_iou: 0.8324616554497093}
  - {level_px: 80, silhouette_iou: 0.9577667596936049, face_iou: 0.833133067544227}
  - {level_px: 160, silhouette_iou: 0.9582826093411324, face_iou: 0.8303647122343631}
  - {level_px: 320, silhouette_iou: 0.9580074523183809, face_iou: 0.833368284843145}
- step: 1488
  train_time_s: 2476.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9659666908037654, face_iou: 0.8520145489991405}
  - {level_px: 40, silhouette_iou: 0.967766874814154, face_iou: 0.8521457050797426}
  - {level_px: 80, silhouette_iou: 0.9659828654433344, face_iou: 0.8523358539667847}
  - {level_px: 160, silhouette_iou: 0.9665437566010117, face_iou: 0.8501810039429026}
  - {level_px: 320, silhouette_iou: 0.9675131601674821, face_iou: 0.8524700379027962}
- step: 1749
  train_time_s: 2776.3
  eval:
  - {level_px: 20, silhouette_iou: 0.9668601838413159, face_iou: 0.8813994184603114}
  - {level_px: 40, silhouette_iou: 0.9722571001494769, face_iou: 0.8965994106173504}
  - {level_px: 80, silhouette_iou: 0.9730475920426224, face_iou: 0.8975803190337791}
  - {level_px: 160, silhouette_iou: 0.973037523557181, face_iou: 0.8969290235568387}
  - {level_px: 320, silhouette_iou: 0.972733423419572, face_iou: 0.895270481231849}
- step: 2018
  train_time_s: 3076.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9733333333333334, face_iou: 0.8864849017848083}
  - {level_px: 40, silhouette_iou: 0.9764311778429144, face_iou: 0.9020192008540094}
  - {level_px: 80, silhouette_iou: 0.9760522821205294, face_iou: 0.9007662516320616}
  - {level_px: 160, silhouette_iou: 0.9758880645173323, face_iou: 0.8962560829632217}
  - {level_px: 320, silhouette_iou: 0.976047898627087, face_iou: 0.9017322580060231}
- step: 2128
  train_time_s: 3210.5
  eval:
  - {level_px: 20, silhouette_iou: 0.9738308698812697, face_iou: 0.8867882484710691}
  - {level_px: 40, silhouette_iou: 0.9763370182252764, face_iou: 0.9008600555022481}
  - {level_px: 80, silhouette_iou: 0.9764060192987427, face_iou: 0.9051682087219473}
  - {level_px: 160, silhouette_iou: 0.9759653006014264, face_iou: 0.901580180647434}
  - {level_px: 320, silhouette_iou: 0.9766402781104977, face_iou: 0.9044826883130052}
