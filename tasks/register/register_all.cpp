#include "tasks/register/register_all.hpp"

#include "engine/components/register_engine.hpp"
#include "tasks/examples/register_examples.hpp"
#include "speech/jaw/register_speech.hpp"
#include "tasks/musculoskeletal/register_musculoskeletal.hpp"
#include "tasks/report/register_report.hpp"

namespace dynopt {

void registerAll(RegistrySet& reg) {
  registerEngine(reg);
  tasks::registerExamples(reg);
  tasks::registerMusculoskeletal(reg);
  speech::registerSpeech(reg);
  tasks::registerReport(reg);  // last: post steps run in order, the report shows the others' files
}

}  // namespace dynopt
