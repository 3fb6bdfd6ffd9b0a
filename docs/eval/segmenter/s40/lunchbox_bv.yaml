segnet:
  product: lunchbox
  num_classes: 6
  architecture: lite0
  input_px: 128
  channels: [96, 64, 48, 32, 16]
  convs_per_stage: 2
  roi_margin: 0.2
train: {batch: 16, lr: 0.0002, lr_final: 5.0e-05, lr_schedule: cosine, weight_decay: 0.0001, dice_weight: 0.5,
  fg_weight: 5.0, pool_size: 384, refresh_per_step: 2, bf16: true, full_view_prob: 0.3, border_prob: 0.3,
  look_prob: 0.8, shapes_prob: 0.5, gamma_prob: 0.5, face_shade_prob: 0.0, seed: 0, eval_every_s: 1500.0,
  checkpoint_every_s: 120.0, eval_frames: 32, ema_decay: 0.999}
step: 45930
train_time_s: 32996.5
commands: [c2f_train_segmenter --product lunchbox --out runs/s20/lunchbox_lite --architecture lite0 --budget-min
    45 --seed 0 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s20/lunchbox_lite.pt
    --out runs/s21/lunchbox_r --budget-min 40 --lr 3e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter
    --resume c2f_pose_ros/models/weights/lunchbox_segnet.pt --out runs/s23/lunchbox_sh --budget-min 35
    --lr 2e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume runs/s23/lunchbox_sh.pt --out
    runs/s23/lunchbox_sh2 --budget-min 35 --lr 1.5e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter
    --resume c2f_pose_ros/models/weights/lunchbox_segnet.pt --out runs/s24/lunchbox_g --budget-min 35
    --lr 2e-4 --threads 1 --eval-every-s 600, c2f_train_segmenter --resume c2f_pose_ros/models/weights/lunchbox_segnet.pt
    --out runs/s32seg/lunchbox_ema --budget-min 28 --lr 2e-4 --threads 1 --eval-every-s 600 --ema-decay
    0.9995, c2f_train_segmenter --resume runs/s32seg/lunchbox_ema.pt --out runs/s33seg/lunchbox_ema2 --budget-min
    90 --lr 2e-4 --threads 1 --eval-every-s 900 --ema-decay 0.9995, c2f_train_segmenter --resume runs/s33seg/lunchbox_ema2.pt
    --out runs/s35seg/lunchbox_128 --input-px 128 --budget-min 45 --lr 2e-4 --threads 1 --eval-every-s
    900 --ema-decay 0.999, c2f_train_segmenter --resume c2f_pose_ros/models/weights/lunchbox_segnet.pt
    --out runs/s38seg/lunchbox_bv --budget-min 100 --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay
    0.999 --border-prob 0.3 --full-view-prob 0.3, c2f_train_segmenter --product lunchbox --resume runs/s38seg/lunchbox_bv.pt
    --out runs/s40seg/lunchbox_bv --budget-min 100 --lr 2e-4 --threads 1 --eval-every-s 1500 --ema-decay
    0.999 --border-prob 0.3 --full-view-prob 0.3]
history:
- step: 779
  train_time_s: 599.5
  eval:
    mean_surface_iou: 0.5012393971062268
    per_class: {lid: 0.5634030515894024, lid_rim: 0.3577549075312964, long_side: 0.4359307171273005, short_side: 0.33074134705332087,
      bottom: 0.8183669622298134}
    silhouette_iou: 0.7089329092739973
- step: 1585
  train_time_s: 1199.7
  eval:
    mean_surface_iou: 0.5864987460543704
    per_class: {lid: 0.6599410564497846, lid_rim: 0.4357934320497227, long_side: 0.5825523772140719, short_side: 0.46777234050794714,
      bottom: 0.7864345240503257}
    silhouette_iou: 0.7701752775212218
- step: 2476
  train_time_s: 1799.5
  eval:
    mean_surface_iou: 0.5622011652225322
    per_class: {lid: 0.6381537705119538, lid_rim: 0.43458178966440414, long_side: 0.5819972212573811,
      short_side: 0.40150826898164504, bottom: 0.7547647756972765}
    silhouette_iou: 0.7147330028183605
- step: 3354
  train_time_s: 2399.7
  eval:
    mean_surface_iou: 0.6064281034298376
    per_class: {lid: 0.7023741444059922, lid_rim: 0.48006450983430615, long_side: 0.6485462669170498,
      short_side: 0.46589419784819514, bottom: 0.7352613981436443}
    silhouette_iou: 0.7699380118818058
- step: 3804
  train_time_s: 2688.6
  eval:
    mean_surface_iou: 0.5988296634952562
    per_class: {lid: 0.6383019502412319, lid_rim: 0.4689438611105022, long_side: 0.6592736192435512, short_side: 0.47437225491008533,
      bottom: 0.7532566319709105}
    silhouette_iou: 0.7438134961654508
- step: 4924
  train_time_s: 3288.6
  eval:
    mean_surface_iou: 0.6441320943925943
    per_class: {lid: 0.8726340902641161, lid_rim: 0.495017404751527, long_side: 0.6699397004473838, short_side: 0.4804137534718897,
      bottom: 0.7026555230280549}
    silhouette_iou: 0.808282958763921
- step: 6299
  train_time_s: 3888.6
  eval:
    mean_surface_iou: 0.5945357788250073
    per_class: {lid: 0.5922496668132633, lid_rim: 0.43493978527406957, long_side: 0.5864516472270817,
      short_side: 0.5501647816642948, bottom: 0.8088730131463274}
    silhouette_iou: 0.733685410325694
- step: 7603
  train_time_s: 4488.3
  eval:
    mean_surface_iou: 0.6226468359475545
    per_class: {lid: 0.6498895086536234, lid_rim: 0.46825239837800414, long_side: 0.6554107239029975,
      short_side: 0.5278509008829734, bottom: 0.811830647920174}
    silhouette_iou: 0.7821803725842957
- step: 9012
  train_time_s: 5083.2
  eval:
    mean_surface_iou: 0.6147758394965827
    per_class: {lid: 0.6923296512110113, lid_rim: 0.4711670229677136, long_side: 0.6756846011131725, short_side: 0.553617819833367,
      bottom: 0.6810801023576492}
    silhouette_iou: 0.7414176317200483
- step: 9644
  train_time_s: 5682.9
  eval:
    mean_surface_iou: 0.6442604299216304
    per_class: {lid: 0.638031417077736, lid_rim: 0.5026752290227349, long_side: 0.7045418918361454, short_side: 0.4933791255170085,
      bottom: 0.8826744861545271}
    silhouette_iou: 0.7918659257446623
- step: 10248
  train_time_s: 6282.0
  eval:
    mean_surface_iou: 0.6828165197309419
    per_class: {lid: 0.794087639317586, lid_rim: 0.5121036561959262, long_side: 0.7152565644092032, short_side: 0.5268708150057434,
      bottom: 0.8657639237262504}
    silhouette_iou: 0.8529498899889265
- step: 10907
  train_time_s: 6881.1
  eval:
    mean_surface_iou: 0.6804361892089524
    per_class: {lid: 0.8070755608053971, lid_rim: 0.5051370777713807, long_side: 0.7089122812713048, short_side: 0.5207108580124941,
      bottom: 0.8603451681841855}
    silhouette_iou: 0.8545888088595531
- step: 11224
  train_time_s: 7173.1
  eval:
    mean_surface_iou: 0.6733566213221629
    per_class: {lid: 0.7419806271168533, lid_rim: 0.5093823864260245, long_side: 0.7172848233898048, short_side: 0.5177922605526215,
      bottom: 0.8803430091255101}
    silhouette_iou: 0.8349119223730512
- step: 11915
  train_time_s: 7772.8
  eval:
    mean_surface_iou: 0.7005092543913601
    per_class: {lid: 0.827055075627493, lid_rim: 0.5163933418568056, long_side: 0.7401983031789839, short_side: 0.5478559176672384,
      bottom: 0.8710436336262799}
    silhouette_iou: 0.8652831494729485
- step: 12570
  train_time_s: 8372.6
  eval:
    mean_surface_iou: 0.6810452947706647
    per_class: {lid: 0.7634135724903705, lid_rim: 0.520828405166296, long_side: 0.6918864822904458, short_side: 0.5582856318848394,
      bottom: 0.8708123820213717}
    silhouette_iou: 0.8228367423673698
- step: 13181
  train_time_s: 8971.8
  eval:
    mean_surface_iou: 0.6668008924818967
    per_class: {lid: 0.7770520693478438, lid_rim: 0.500685419105837, long_side: 0.6873228162625488, short_side: 0.4965225364239151,
      bottom: 0.872421621269339}
    silhouette_iou: 0.8154522111269615
- step: 13489
  train_time_s: 9263.5
  eval:
    mean_surface_iou: 0.6374845581608728
    per_class: {lid: 0.7392622788864508, lid_rim: 0.502841077592854, long_side: 0.6598594475457518, short_side: 0.4825586263487828,
      bottom: 0.8029013604305244}
    silhouette_iou: 0.8085127927538251
- step: 14145
  train_time_s: 9863.2
  eval:
    mean_surface_iou: 0.6749578301761888
    per_class: {lid: 0.779536582214399, lid_rim: 0.5225840946602506, long_side: 0.732831376118712, short_side: 0.47053628452818136,
      bottom: 0.8693008133594011}
    silhouette_iou: 0.8170971882192729
- step: 14812
  train_time_s: 10462.8
  eval:
    mean_surface_iou: 0.6528562067954382
    per_class: {lid: 0.6881307854746909, lid_rim: 0.4901143352458001, long_side: 0.7119260289959154, short_side: 0.4898236733493662,
      bottom: 0.8842862109114186}
    silhouette_iou: 0.7849442134720629
- step: 15503
  train_time_s: 11061.9
  eval:
    mean_surface_iou: 0.667442141301757
    per_class: {lid: 0.6690337683053973, lid_rim: 0.5611241133258328, long_side: 0.6921175669367859, short_side: 0.5246144362127233,
      bottom: 0.8903208217280457}
    silhouette_iou: 0.7922514334512627
- step: 15828
  train_time_s: 11354.5
  eval:
    mean_surface_iou: 0.7026847708960418
    per_class: {lid: 0.7139862582974263, lid_rim: 0.5877441733868415, long_side: 0.7391677770464433, short_side: 0.5682545269416667,
      bottom: 0.9042711188078305}
    silhouette_iou: 0.8205939415458932
- step: 16953
  train_time_s: 11954.1
  eval:
    mean_surface_iou: 0.7380822961906532
    per_class: {lid: 0.6956881573785193, lid_rim: 0.5984605686606284, long_side: 0.800365539233979, short_side: 0.6678522768017211,
      bottom: 0.9280449388784185}
    silhouette_iou: 0.8328076987659838
    trained_weights_surface_iou: 0.7305840084104762
- step: 17939
  train_time_s: 12553.7
  eval:
    mean_surface_iou: 0.7422578162677118
    per_class: {lid: 0.6909284286374545, lid_rim: 0.6100604141324218, long_side: 0.8080240096443234, short_side: 0.6695318008743477,
      bottom: 0.9327444280500117}
    silhouette_iou: 0.8381598319624664
    trained_weights_surface_iou: 0.7440102035201684
- step: 18609
  train_time_s: 13025.0
  eval:
    mean_surface_iou: 0.7410206610246839
    per_class: {lid: 0.692579235846723, lid_rim: 0.6057920146405086, long_side: 0.8137556882280615, short_side: 0.6619735190851535,
      bottom: 0.9310028473229733}
    silhouette_iou: 0.8378606753348836
    trained_weights_surface_iou: 0.6995179670889271
- step: 20262
  train_time_s: 13924.2
  eval:
    mean_surface_iou: 0.7386355765446575
    per_class: {lid: 0.6977451826179386, lid_rim: 0.5951761402256078, long_side: 0.8302800696678067, short_side: 0.6464351109281629,
      bottom: 0.9235413792837712}
    silhouette_iou: 0.8379689275246714
    trained_weights_surface_iou: 0.7681134219953862
- step: 21255
  train_time_s: 14823.6
  eval:
    mean_surface_iou: 0.7416195923501647
    per_class: {lid: 0.681342094819372, lid_rim: 0.6026180779242186, long_side: 0.828304066739727, short_side: 0.6767361529786434,
      bottom: 0.9190975692888629}
    silhouette_iou: 0.8294471566854038
    trained_weights_surface_iou: 0.7487341898307504
- step: 22617
  train_time_s: 15722.8
  eval:
    mean_surface_iou: 0.7550677860309124
    per_class: {lid: 0.7629620217884926, lid_rim: 0.6181086633945897, long_side: 0.8492702038531837, short_side: 0.6339442252903791,
      bottom: 0.9110538158279169}
    silhouette_iou: 0.8675869453254181
    trained_weights_surface_iou: 0.7508452658961381
- step: 24275
  train_time_s: 16622.0
  eval:
    mean_surface_iou: 0.767360579954593
    per_class: {lid: 0.7544753670215671, lid_rim: 0.620755552120731, long_side: 0.8516153170162968, short_side: 0.6963541916845651,
      bottom: 0.9136024719298045}
    silhouette_iou: 0.8626502547031148
    trained_weights_surface_iou: 0.735054366975327
- step: 25923
  train_time_s: 17521.5
  eval:
    mean_surface_iou: 0.7568350556164262
    per_class: {lid: 0.7758437092992967, lid_rim: 0.5865828781996447, long_side: 0.7995952735771464, short_side: 0.7048550588613874,
      bottom: 0.9172983581446555}
    silhouette_iou: 0.8604223146715586
    trained_weights_surface_iou: 0.7892854179168987
- step: 27251
  train_time_s: 18387.3
  eval:
    mean_surface_iou: 0.753329922028242
    per_class: {lid: 0.7577792205413348, lid_rim: 0.5950272593205522, long_side: 0.7951699572314578, short_side: 0.6959679987263174,
      bottom: 0.9227051743215474}
    silhouette_iou: 0.8561839736899896
    trained_weights_surface_iou: 0.7553879221854618
- step: 28306
  train_time_s: 19286.6
  eval:
    mean_surface_iou: 0.8123526971342823
    per_class: {lid: 0.9347403784051709, lid_rim: 0.7158681765389082, long_side: 0.8106717859735912, short_side: 0.6555556311716948,
      bottom: 0.9449275135820461}
    silhouette_iou: 0.9232737962859008
    trained_weights_surface_iou: 0.7803929373459004
- step: 29571
  train_time_s: 20186.1
  eval:
    mean_surface_iou: 0.8367863109936116
    per_class: {lid: 0.9289672756913656, lid_rim: 0.7405142933278065, long_side: 0.8476293121956665, short_side: 0.7162988527738736,
      bottom: 0.9505218209793452}
    silhouette_iou: 0.9405806906887245
    trained_weights_surface_iou: 0.8484518047239197
- step: 30647
  train_time_s: 21074.5
  eval:
    mean_surface_iou: 0.8155835076174153
    per_class: {lid: 0.7947307543470957, lid_rim: 0.7604663725578464, long_side: 0.85909417063619, short_side: 0.7165749100785437,
      bottom: 0.9470513304674002}
    silhouette_iou: 0.8939309457430838
    trained_weights_surface_iou: 0.7915003511794745
- step: 32763
  train_time_s: 22573.2
  eval:
    mean_surface_iou: 0.8334296116688155
    per_class: {lid: 0.9367324171948553, lid_rim: 0.7313112173724926, long_side: 0.8537639114131508, short_side: 0.700398646218,
      bottom: 0.9449418661455788}
    silhouette_iou: 0.9474905562496804
    trained_weights_surface_iou: 0.8197979687462593
- step: 34741
  train_time_s: 24071.7
  eval:
    mean_surface_iou: 0.8092351571977623
    per_class: {lid: 0.8608244535971205, lid_rim: 0.7392062306142317, long_side: 0.8899381410313383, short_side: 0.755024232159485,
      bottom: 0.801182728586636}
    silhouette_iou: 0.8658929709461926
    trained_weights_surface_iou: 0.8048384038675799
- step: 36617
  train_time_s: 25570.5
  eval:
    mean_surface_iou: 0.8618797988550503
    per_class: {lid: 0.9382845741665848, lid_rim: 0.76971200762533, long_side: 0.8886906158812251, short_side: 0.761928447601144,
      bottom: 0.9507833490009675}
    silhouette_iou: 0.9473653825354649
    trained_weights_surface_iou: 0.8505618038625894
- step: 38666
  train_time_s: 27044.9
  eval:
    mean_surface_iou: 0.8638734969210032
    per_class: {lid: 0.9429990199610504, lid_rim: 0.7672142027542724, long_side: 0.8965663058186739, short_side: 0.7608611369172585,
      bottom: 0.9517268191537614}
    silhouette_iou: 0.9483096132866361
    trained_weights_surface_iou: 0.8630917849996834
- step: 40152
  train_time_s: 28543.1
  eval:
    mean_surface_iou: 0.8692524186180387
    per_class: {lid: 0.9461808098511518, lid_rim: 0.749772452588072, long_side: 0.9123698840519835, short_side: 0.786353893606375,
      bottom: 0.9515850529926108}
    silhouette_iou: 0.9513696219608764
    trained_weights_surface_iou: 0.8663715091880594
- step: 41672
  train_time_s: 30040.9
  eval:
    mean_surface_iou: 0.868228284784864
    per_class: {lid: 0.9469165031335064, lid_rim: 0.7609473415209778, long_side: 0.9064363506516694, short_side: 0.7729359183426949,
      bottom: 0.9539053102754718}
    silhouette_iou: 0.9512548294459003
    trained_weights_surface_iou: 0.8725329275887151
- step: 43621
  train_time_s: 31539.0
  eval:
    mean_surface_iou: 0.8576846803341731
    per_class: {lid: 0.946383223879541, lid_rim: 0.7537433579489196, long_side: 0.8949785751366, short_side: 0.7452616183625347,
      bottom: 0.9480566263432703}
    silhouette_iou: 0.9511111241414341
    trained_weights_surface_iou: 0.8378099049153361
- step: 45930
  train_time_s: 32996.5
  eval:
    mean_surface_iou: 0.8426533726290906
    per_class: {lid: 0.887119799337492, lid_rim: 0.7785375394418171, long_side: 0.9197931431107328, short_side: 0.8086996350748622,
      bottom: 0.8191167461805491}
    silhouette_iou: 0.8811263018811946
    trained_weights_surface_iou: 0.8460713108087099
