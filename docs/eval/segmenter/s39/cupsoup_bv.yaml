segnet:
  product: cupsoup
  num_classes: 7
  architecture: lite0
  input_px: 128
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.0002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.4, border_prob: 0.3,
  look_prob: 0.8, shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.0, seed: 0, eval_every_s: 1500.0,
  checkpoint_every_s: 120.0, eval_frames: 32, ema_decay: 0.999}
step: 33125
train_time_s: 23460.0
commands: [c2f_train_segmenter --product cupsoup --out runs/s20/cupsoup_lite --architecture lite0 --budget-min
    45 --seed 0 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s20/cupsoup_lite.pt
    --out runs/s21/cupsoup_r --budget-min 40 --lr 3e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter
    --resume c2f_pose_ros/models/weights/cupsoup_segnet.pt --out runs/s23/cupsoup_sh --budget-min 35 --lr
    2e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume c2f_pose_ros/models/weights/cupsoup_segnet.pt
    --out runs/s32seg/cupsoup_ema --budget-min 28 --lr 2e-4 --threads 1 --eval-every-s 600 --ema-decay
    0.9995, c2f_train_segmenter --resume runs/s32seg/cupsoup_ema.pt --out runs/s35seg/cupsoup_128 --input-px
    128 --budget-min 45 --lr 2e-4 --threads 1 --eval-every-s 900 --ema-decay 0.999, c2f_train_segmenter
    --resume c2f_pose_ros/models/weights/cupsoup_segnet.pt --out runs/s37seg/cupsoup_bv --budget-min 100
    --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay 0.999 --full-view-prob 0.4 --border-prob 0.3,
  c2f_train_segmenter --resume runs/s37seg/cupsoup_bv.pt --out runs/s39seg/cupsoup_bv --budget-min 100
    --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay 0.999 --border-prob 0.3 --full-view-prob 0.4]
history:
- step: 1128
  train_time_s: 599.8
  eval:
    mean_surface_iou: 0.5370170461485828
    per_class: {lid: 0.6085151991972817, bottom: 0.5814065886094698, label: 0.3401487741656766, side: 0.4661897651142142,
      back_panel: 0.612616450280592, lid_mark: 0.6132254995242626}
    silhouette_iou: 0.587262046623592
- step: 2205
  train_time_s: 1199.6
  eval:
    mean_surface_iou: 0.49692050314702363
    per_class: {lid: 0.5378324288958165, bottom: 0.5639056078075212, label: 0.48605464223282857, side: 0.2590625044348678,
      back_panel: 0.47608749896032604, lid_mark: 0.6585803365507816}
    silhouette_iou: 0.4845192821087319
- step: 3306
  train_time_s: 1799.3
  eval:
    mean_surface_iou: 0.6178807650064728
    per_class: {lid: 0.6596526870797659, bottom: 0.7720560556684842, label: 0.5792533772571387, side: 0.4408510179234669,
      back_panel: 0.626650491411291, lid_mark: 0.62882096069869}
    silhouette_iou: 0.6587353902524401
- step: 4318
  train_time_s: 2399.4
  eval:
    mean_surface_iou: 0.6689012052534427
    per_class: {lid: 0.68605347396541, bottom: 0.8140149942077769, label: 0.6919166456600285, side: 0.5081786584491902,
      back_panel: 0.6905374927649043, lid_mark: 0.6227059664733455}
    silhouette_iou: 0.737868709348219
- step: 4861
  train_time_s: 2692.2
  eval:
    mean_surface_iou: 0.6506662124206538
    per_class: {lid: 0.6607960141359134, bottom: 0.786279711041446, label: 0.6702975125995773, side: 0.4782590731804059,
      back_panel: 0.6865986834595335, lid_mark: 0.6217662801070473}
    silhouette_iou: 0.6971570186760238
- step: 5786
  train_time_s: 3292.1
  eval:
    mean_surface_iou: 0.7332568614923173
    per_class: {lid: 0.7909648180651245, bottom: 0.878494072881604, label: 0.6942876901798064, side: 0.6219677340242901,
      back_panel: 0.722883892745685, lid_mark: 0.6909429610573937}
    silhouette_iou: 0.7976642871997645
- step: 6890
  train_time_s: 3891.9
  eval:
    mean_surface_iou: 0.7533171517622484
    per_class: {lid: 0.7410262460997928, bottom: 0.906845812486939, label: 0.80309306379644, side: 0.6788154087006025,
      back_panel: 0.7094850396906167, lid_mark: 0.6806373397990995}
    silhouette_iou: 0.8216883651898127
- step: 8262
  train_time_s: 4491.7
  eval:
    mean_surface_iou: 0.7423527594942397
    per_class: {lid: 0.7950786396197012, bottom: 0.8364446921147952, label: 0.8057661705513433, side: 0.6643418501003641,
      back_panel: 0.6611705475141598, lid_mark: 0.6913146570650742}
    silhouette_iou: 0.8145640252745256
- step: 9547
  train_time_s: 5086.6
  eval:
    mean_surface_iou: 0.7452297587879152
    per_class: {lid: 0.8089558206170454, bottom: 0.8103589778182513, label: 0.758563033667738, side: 0.7106049064770817,
      back_panel: 0.6826581171670068, lid_mark: 0.700237696980368}
    silhouette_iou: 0.8331853633319098
- step: 10236
  train_time_s: 5686.6
  eval:
    mean_surface_iou: 0.7924968863356305
    per_class: {lid: 0.8105228325612177, bottom: 0.8976149428851378, label: 0.844715350929104, side: 0.7692043805251353,
      back_panel: 0.7401815251505641, lid_mark: 0.692742285962625}
    silhouette_iou: 0.8741238705942469
- step: 10961
  train_time_s: 6286.1
  eval:
    mean_surface_iou: 0.7972733228178058
    per_class: {lid: 0.8344791319293026, bottom: 0.9019097535996144, label: 0.7968501041794338, side: 0.7225949703142347,
      back_panel: 0.714670310619812, lid_mark: 0.8131356662644371}
    silhouette_iou: 0.8568839670564357
- step: 11653
  train_time_s: 6885.7
  eval:
    mean_surface_iou: 0.7571186244593578
    per_class: {lid: 0.8084008647558921, bottom: 0.8725594432630969, label: 0.774401294013689, side: 0.7035518125228853,
      back_panel: 0.6949382285736416, lid_mark: 0.688860103626943}
    silhouette_iou: 0.8239077585608113
- step: 11987
  train_time_s: 7178.3
  eval:
    mean_surface_iou: 0.8174887193875922
    per_class: {lid: 0.8555817214828143, bottom: 0.9170609143277363, label: 0.8424151485003181, side: 0.7638243845961556,
      back_panel: 0.7801744015427828, lid_mark: 0.7458757458757459}
    silhouette_iou: 0.8922924295697592
- step: 13073
  train_time_s: 7778.2
  eval:
    mean_surface_iou: 0.8085375183090163
    per_class: {lid: 0.7771238767296984, bottom: 0.9106143846724413, label: 0.8892195994769803, side: 0.7885843641361469,
      back_panel: 0.7817343409760471, lid_mark: 0.7039485438627836}
    silhouette_iou: 0.8720035885167464
    trained_weights_surface_iou: 0.7845096036104465
- step: 14070
  train_time_s: 8378.1
  eval:
    mean_surface_iou: 0.8012346454657463
    per_class: {lid: 0.7752725572954617, bottom: 0.9032801923982843, label: 0.8789367088607595, side: 0.7726538288347946,
      back_panel: 0.7719751375414724, lid_mark: 0.7052894478637053}
    silhouette_iou: 0.8616008374246245
    trained_weights_surface_iou: 0.7856483617019872
- step: 14736
  train_time_s: 8848.9
  eval:
    mean_surface_iou: 0.7965080128981826
    per_class: {lid: 0.7765994030179232, bottom: 0.8862462477060875, label: 0.8776012681709332, side: 0.7549974173553718,
      back_panel: 0.7760860867184703, lid_mark: 0.7075176544203093}
    silhouette_iou: 0.8525732655764103
    trained_weights_surface_iou: 0.7887981468150346
- step: 15788
  train_time_s: 9748.6
  eval:
    mean_surface_iou: 0.8261246003629127
    per_class: {lid: 0.8479281064640877, bottom: 0.9443034475826716, label: 0.8763394001538067, side: 0.7956604737450595,
      back_panel: 0.7673149806338762, lid_mark: 0.7252011935979745}
    silhouette_iou: 0.8909485320337572
    trained_weights_surface_iou: 0.7956075557776904
- step: 17052
  train_time_s: 10648.5
  eval:
    mean_surface_iou: 0.804328678203419
    per_class: {lid: 0.848966896854105, bottom: 0.941977649171822, label: 0.8174031505433591, side: 0.717350667518904,
      back_panel: 0.7759124240959805, lid_mark: 0.724361281036344}
    silhouette_iou: 0.8527238927755467
    trained_weights_surface_iou: 0.7998647899209641
- step: 18102
  train_time_s: 11536.4
  eval:
    mean_surface_iou: 0.8092832847074557
    per_class: {lid: 0.8508332761813319, bottom: 0.92255315911598, label: 0.9044582649103805, side: 0.7215706704790521,
      back_panel: 0.7304225797525399, lid_mark: 0.7258617578054503}
    silhouette_iou: 0.8566213229679617
    trained_weights_surface_iou: 0.7922820929815303
- step: 20035
  train_time_s: 13035.3
  eval:
    mean_surface_iou: 0.8387954346738818
    per_class: {lid: 0.843060022897018, bottom: 0.9148242344883158, label: 0.9216854944902627, side: 0.7826675145979072,
      back_panel: 0.8574131696240854, lid_mark: 0.7131221719457014}
    silhouette_iou: 0.8909852888904177
    trained_weights_surface_iou: 0.8150681191253715
- step: 21485
  train_time_s: 14534.1
  eval:
    mean_surface_iou: 0.8386306667239523
    per_class: {lid: 0.8041157591702365, bottom: 0.9122182231483236, label: 0.9116499537971867, side: 0.8181256361785663,
      back_panel: 0.8675584860204146, lid_mark: 0.7181159420289855}
    silhouette_iou: 0.8912406089248598
    trained_weights_surface_iou: 0.8330841761409865
- step: 23209
  train_time_s: 16032.9
  eval:
    mean_surface_iou: 0.852534683092815
    per_class: {lid: 0.8015794533717896, bottom: 0.9270628345094697, label: 0.9065854366115462, side: 0.893823853162341,
      back_panel: 0.8708819057273188, lid_mark: 0.7152746151744239}
    silhouette_iou: 0.9145065912144764
    trained_weights_surface_iou: 0.8379258023111639
- step: 25326
  train_time_s: 17496.6
  eval:
    mean_surface_iou: 0.8466633239346041
    per_class: {lid: 0.80030993718972, bottom: 0.9229860228716645, label: 0.9159245361323903, side: 0.8707699089801104,
      back_panel: 0.8518986293428299, lid_mark: 0.7180909090909091}
    silhouette_iou: 0.9113464161348636
    trained_weights_surface_iou: 0.831531471184004
- step: 27215
  train_time_s: 18995.7
  eval:
    mean_surface_iou: 0.8492860477688531
    per_class: {lid: 0.805045084610845, bottom: 0.913922259698589, label: 0.9081476701535117, side: 0.8641946845981429,
      back_panel: 0.884781269254467, lid_mark: 0.7196253182975627}
    silhouette_iou: 0.9044015738783181
    trained_weights_surface_iou: 0.807173423544418
- step: 29327
  train_time_s: 20494.9
  eval:
    mean_surface_iou: 0.8535726653158839
    per_class: {lid: 0.803834120100999, bottom: 0.9275217996348641, label: 0.9275442573589215, side: 0.8977475438643201,
      back_panel: 0.8482019730561154, lid_mark: 0.7165862978800837}
    silhouette_iou: 0.908898286196557
    trained_weights_surface_iou: 0.8263634290065666
- step: 30908
  train_time_s: 21993.1
  eval:
    mean_surface_iou: 0.881288950625136
    per_class: {lid: 0.8353316275268933, bottom: 0.930592345195593, label: 0.9470258735662843, side: 0.9165724405694435,
      back_panel: 0.8528001023257797, lid_mark: 0.8054113145668216}
    silhouette_iou: 0.9276107110078715
    trained_weights_surface_iou: 0.8626438169601447
- step: 33125
  train_time_s: 23460.0
  eval:
    mean_surface_iou: 0.8507996661721982
    per_class: {lid: 0.7715517808075097, bottom: 0.9305582222904907, label: 0.9235791686047513, side: 0.9004187560012803,
      back_panel: 0.8436688962505011, lid_mark: 0.7350211730786558}
    silhouette_iou: 0.9010700062941547
    trained_weights_surface_iou: 0.8705737872791041
