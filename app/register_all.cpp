/// \file register_all.cpp
#include "app/register_all.hpp"

#include "engine/components/register_engine.hpp"
#include "speech/jaw/register_speech.hpp"
#include "tasks/examples/register_examples.hpp"
#include "tasks/jump/register_jump.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/report/register_report.hpp"
#include "tasks/walk/register_walk.hpp"

namespace dynopt::app {

void registerAll(RegistrySet& reg) {
  registerEngine(reg);
  tasks::registerExamples(reg);
  tasks::registerMusculoskeletal(reg);
  speech::registerSpeech(reg);
  tasks::registerJump(reg);    // before the report, which shows jump_metrics.json
  tasks::registerWalk(reg);    // before the report, which shows walk_metrics.json
  tasks::registerReport(reg);  // last: post steps run in order, the report shows the others' files
}

}  // namespace dynopt::app
