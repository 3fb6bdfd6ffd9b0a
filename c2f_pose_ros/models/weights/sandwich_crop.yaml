decoder:
  product: sandwich
  num_classes: 7
  architecture: crop
  diameter_m: 0.180953
  camera: [640, 480, 615.0, 615.0, 319.5, 239.5]
  levels_px: [20, 40, 80, 160, 320]
  crop_px: [12, 24, 48, 96, 192]
  fill: 0.95
  distance_range_m: [0.36, 0.58]
  channels: [256, 128, 96, 64, 32, 16]
  fc_dim: 512
train: {batch: 16, lr: 0.0005, weight_decay: 1.0e-05, optimizer: adamw, momentum: 0.9, ce_weight: 0.1,
  bf16: true, seed: 0, eval_every_s: 300.0, checkpoint_every_s: 120.0, eval_poses: 48, lr_schedule: cosine,
  lr_final: 5.0e-05, workers: 0}
step: 5029
train_time_s: 3665.8
commands: [c2f_train_decoder --resume /work/main/runs/sandwich_crop.pt --out /work/main/runs/sandwich_crop
    --budget-min 12 --lr 5e-4 --eval-every-s 400, c2f_train_decoder --resume /work/main/runs/sandwich_crop.pt
    --out /work/main/runs/sandwich_crop --budget-min 30 --lr 5e-4]
history:
- step: 389
  train_time_s: 300.1
  eval:
  - {level_px: 20, silhouette_iou: 0.8744047619047619, face_iou: 0.7152496067928715}
  - {level_px: 40, silhouette_iou: 0.8547083884236815, face_iou: 0.7028377607295043}
  - {level_px: 80, silhouette_iou: 0.8556134047077804, face_iou: 0.6934750793311745}
  - {level_px: 160, silhouette_iou: 0.8518286619277374, face_iou: 0.6931311010435376}
  - {level_px: 320, silhouette_iou: 0.8484932169658018, face_iou: 0.6890352767839724}
- step: 793
  train_time_s: 599.8
  eval:
  - {level_px: 20, silhouette_iou: 0.9174641148325359, face_iou: 0.8006266161991493}
  - {level_px: 40, silhouette_iou: 0.9034391534391535, face_iou: 0.7873603403356079}
  - {level_px: 80, silhouette_iou: 0.90292752457878, face_iou: 0.786678007890377}
  - {level_px: 160, silhouette_iou: 0.9039989019033675, face_iou: 0.7887676858765809}
  - {level_px: 320, silhouette_iou: 0.9023717507423791, face_iou: 0.7854084219767897}
- step: 1300
  train_time_s: 900.0
  eval:
  - {level_px: 20, silhouette_iou: 0.9315634218289085, face_iou: 0.8570110416858455}
  - {level_px: 40, silhouette_iou: 0.9140232524759581, face_iou: 0.8450858860579742}
  - {level_px: 80, silhouette_iou: 0.9131458749643163, face_iou: 0.845185035812869}
  - {level_px: 160, silhouette_iou: 0.9124742295643792, face_iou: 0.8405296454593759}
  - {level_px: 320, silhouette_iou: 0.9176932948704547, face_iou: 0.8472397250158369}
- step: 2179
  train_time_s: 1587.6
  eval:
  - {level_px: 20, silhouette_iou: 0.9705882352941176, face_iou: 0.9327464508141078}
  - {level_px: 40, silhouette_iou: 0.9679709925970691, face_iou: 0.9341185227005359}
  - {level_px: 80, silhouette_iou: 0.9619797525309336, face_iou: 0.9268091560151572}
  - {level_px: 160, silhouette_iou: 0.9616943047947775, face_iou: 0.9207771411324212}
  - {level_px: 320, silhouette_iou: 0.9631735375362775, face_iou: 0.9245276147829391}
- step: 2867
  train_time_s: 2201.9
  eval:
  - {level_px: 20, silhouette_iou: 0.9596083231334149, face_iou: 0.9226846433660287}
  - {level_px: 40, silhouette_iou: 0.9574051776038531, face_iou: 0.9215242053861679}
  - {level_px: 80, silhouette_iou: 0.9573598349896869, face_iou: 0.9181410872966226}
  - {level_px: 160, silhouette_iou: 0.9565054262693343, face_iou: 0.9108250095896194}
  - {level_px: 320, silhouette_iou: 0.9569157615029602, face_iou: 0.9133529472929922}
- step: 2987
  train_time_s: 2501.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9663608562691132, face_iou: 0.9284663542063688}
  - {level_px: 40, silhouette_iou: 0.9618045112781954, face_iou: 0.9223166865586898}
  - {level_px: 80, silhouette_iou: 0.9558400836164097, face_iou: 0.9134171866393149}
  - {level_px: 160, silhouette_iou: 0.9545700580472964, face_iou: 0.9070648762118451}
  - {level_px: 320, silhouette_iou: 0.9567391163062754, face_iou: 0.9110850831497631}
- step: 3506
  train_time_s: 2801.2
  eval:
  - {level_px: 20, silhouette_iou: 0.9711833231146536, face_iou: 0.9412960537999039}
  - {level_px: 40, silhouette_iou: 0.9714026327734907, face_iou: 0.9387149509980343}
  - {level_px: 80, silhouette_iou: 0.9694265597349297, face_iou: 0.9380428970066111}
  - {level_px: 160, silhouette_iou: 0.9688044204719815, face_iou: 0.9304298702822112}
  - {level_px: 320, silhouette_iou: 0.9699183910305004, face_iou: 0.9344261499345915}
- step: 4038
  train_time_s: 3101.5
  eval:
  - {level_px: 20, silhouette_iou: 0.976701410177805, face_iou: 0.9419124743803043}
  - {level_px: 40, silhouette_iou: 0.9763707967282642, face_iou: 0.9533643844721881}
  - {level_px: 80, silhouette_iou: 0.9718961625282168, face_iou: 0.9460529387392533}
  - {level_px: 160, silhouette_iou: 0.9710754692117994, face_iou: 0.9388304321692851}
  - {level_px: 320, silhouette_iou: 0.9741670882755261, face_iou: 0.94291443331748}
- step: 4570
  train_time_s: 3401.8
  eval:
  - {level_px: 20, silhouette_iou: 0.9772587584511371, face_iou: 0.9412204889948815}
  - {level_px: 40, silhouette_iou: 0.9796414463688848, face_iou: 0.9617727067508626}
  - {level_px: 80, silhouette_iou: 0.9764350453172206, face_iou: 0.9535547331438243}
  - {level_px: 160, silhouette_iou: 0.9749180776821886, face_iou: 0.9452351524599872}
  - {level_px: 320, silhouette_iou: 0.9770300964693668, face_iou: 0.9524313224334072}
- step: 5029
  train_time_s: 3665.8
  eval:
  - {level_px: 20, silhouette_iou: 0.980319803198032, face_iou: 0.9476755574687017}
  - {level_px: 40, silhouette_iou: 0.980109322805952, face_iou: 0.9603850155897309}
  - {level_px: 80, silhouette_iou: 0.9765695744038636, face_iou: 0.9564267742474616}
  - {level_px: 160, silhouette_iou: 0.9743717882230918, face_iou: 0.9472621707239975}
  - {level_px: 320, silhouette_iou: 0.9778655885341261, face_iou: 0.9539903257253745}
