k0:
 k1:
  k2:
   k3:
    k4:
     k5:
      k6:
       k7:
        k8:
         k9:
          k10:
           k11:
            k12:
             k13:
              k14:
               k15:
                k16:
                 k17:
                  k18:
                   k19:
                    k20:
                     k21:
                      k22:
                       k23:
                        k24:
                         k25:
                          k26:
                           k27:
                            k28:
                             k29:
                              k30:
                               k31:
                                k32:
                                 k33:
                                  k34:
                                   k35:
                                    k36:
                                     k37:
                                      k38:
                                       k39:
   '                               7777 k40:
                                         k41:
                                          k42:
                                           k4plug                                           k44:
                                             k45:
                                              k46:
         &                                     k47:
      "                                         k48:
                                                 k49:
                                                  k50:
                                                   k51:
                                                    k52:
                                                     k53:
                                        name: x
model: {plugin: pd, mesh: {generate              k27:
                                                       k55:
                                                        k56:
             name: x
model: {plugin: pd, mesh: {generate: rectangle, size: [0.1, a: 1b:0.1in: pd, mesh: {generate              k27:
                                                       k55:
                                                        k56:
             name: x
model: {plugin: pd, mesh: {generate: rectangle, size: [0.1, a: 1b:0.1], spacing:  20.01}}
stop: {loss_below: 1.0e-6}
                                            k59:
                                                            k60:
                                                             k61:
                                                              k62:
                     $                                         k63:
                                                                k64:
                                                                 k65:
                                                                  k66:
                                                                   k67:
                                                            : rectangle, si        k68:
                             ], spacing:  20.01}}
stop: {loss_below: 1.0e-6}
                                            k59:
                                                            k60:
                                                             k61:
                                                              k62:
                     $                                         k63:
                                                                k64:
                                                                 k65:
                                                                  k66:
                                                                   k67:
                                                            : rectangle, si        k68:
                                                                     k69:
                                                                      k69:
                                                                       k71:
                                                                        k72:
                             ze: [0.1, a: 1b:0.1], spacing:  20.01}}
stop: {loss_belo                                            k73:
                                                                          k74:
                                                                           k75:
                                                                            k76:
                                                                             k77:
                                                                              k78:
              w:                1.0 e-6}
                          