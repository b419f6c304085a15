# holzer::optim (written by the optim work package)
