// `crackfx farm`: a shot on a render farm. `farm chunks` prints the bake command and one render
// command per chunk of frames (text or JSON) for any farm manager; `farm slurm` submits them to
// Slurm as one bake job and one job array of chunks that waits for it, and on a rerun submits only
// the chunks that still lack frames.
#include <unistd.h>

#include <cctype>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/console.h"
#include "cli/render_setup.h"
#include "cli/slurm_client.h"
#include "io/exr_write.h"
#include "job/farm_plan.h"
#include "job/frame_range.h"
#include "job/json.h"
#include "job/output_pattern.h"
#include "job/param_text.h"
#include "job/render_job.h"
#include "job/resume.h"

namespace crackfx::cli {
namespace {

const std::vector<OptionSpec> kFarmOptions = {
    {"chunk", true, false},         {"cache", true, false},     {"crackfx", true, false},
    {"json", false, false},         {"partition", true, false}, {"max-running", true, false},
    {"cpus-per-task", true, false}, {"sbatch", true, true},     {"name", true, false},
    {"logs", true, false},          {"dry-run", false, false},  {"wait", false, false},
    {"quiet", false, false},        {"help", false, false},
};

void help() {
  std::fputs(
      "usage: crackfx farm slurm  [farm options] -- render RENDER-OPTIONS\n"
      "       crackfx farm chunks [farm options] -- render RENDER-OPTIONS\n"
      "\n"
      "A shot on a render farm. RENDER-OPTIONS are those of a `crackfx render` command line\n"
      "(--clip, --set, --params, --frames, --out, ...; the word render after -- may be left\n"
      "out). The shot is split into chunks of\n"
      "frames; its simulation is baked once (`crackfx bake`) into a cache folder every node\n"
      "sees, then each chunk is rendered with `crackfx render --frames CHUNK --resume`.\n"
      "\n"
      "  farm chunks   prints the bake command and one command line per chunk, for OpenCue,\n"
      "                Deadline or a shell loop (--json: as a JSON document)\n"
      "  farm slurm    submits one bake job and one job array of chunks that starts when the\n"
      "                bake has succeeded; prints the job ids and how to watch them. A rerun\n"
      "                submits only the chunks that still lack finished frames (with a bake\n"
      "                job that finds the simulation there and ends at once)\n"
      "\n"
      "  --chunk N            frames per chunk (default 10)\n"
      "  --cache DIR          the shared cache folder (sets cacheFolder); default: the\n"
      "                       cacheFolder the render options set\n"
      "  --crackfx PATH       the crackfx program on the nodes (default: this one)\n"
      "  --json               (chunks) the plan as JSON\n"
      "  --partition NAME     (slurm) the partition to run in\n"
      "  --max-running N      (slurm) at most N chunks at once\n"
      "  --cpus-per-task N    (slurm) CPUs per job; crackfx renders on the CPUs it is given\n"
      "  --sbatch OPTION      (slurm) one more sbatch option, e.g. --sbatch=--time=2:00:00\n"
      "                       (repeat for each)\n"
      "  --name NAME          (slurm) the jobs' name (default crackfx-OUTPUT-NAME)\n"
      "  --logs DIR           (slurm) job scripts and logs (default: farm-logs/ beside the\n"
      "                       frames); a failed chunk's log names its frames and why\n"
      "  --dry-run            (slurm) print the sbatch commands and job scripts, submit nothing\n"
      "  --wait               (slurm) wait until the jobs have ended, then check the frames:\n"
      "                       exit 0 only when every frame is finished\n"
      "  --quiet              only errors\n"
      "\n"
      "examples:\n"
      "  crackfx farm chunks --chunk 10 --cache /shared/cache -- \\\n"
      "      render --clip Source=plate.exr --clip FrontMatte=fh.exr --clip BackMatte=bh.exr \\\n"
      "      --frames 1-240 --out /shared/shot/shot.####.exr\n"
      "  crackfx farm slurm --chunk 10 --max-running 8 --cache /shared/cache -- \\\n"
      "      render --clip Source=plate.exr --clip FrontMatte=fh.exr --clip BackMatte=bh.exr \\\n"
      "      --frames 1-240 --out /shared/shot/shot.####.exr\n",
      stdout);
}

// The farm side and the render side of the command line.
struct FarmRequest {
  std::string manager;  // "slurm" or "chunks"
  Args farm;
  std::vector<std::string> renderWords;  // after "--" (a leading "render" dropped)
  Args render;
  std::vector<int> frames;
  int chunkSize = 10;
};

Status parseFarmRequest(int argc, char** argv, FarmRequest* request) {
  int separator = 2;
  while (separator < argc && std::string(argv[separator]) != "--") ++separator;
  Status status = parseArgs(separator, argv, 2, kFarmOptions, &request->farm);
  if (!status.ok()) return status;
  if (!request->farm.positional.empty()) {
    return Status::error("unexpected argument '" + request->farm.positional.front() +
                         "'; put the render options after --");
  }
  if (request->farm.has("help")) return Status::success();
  for (int i = separator + 1; i < argc; ++i) request->renderWords.push_back(argv[i]);
  if (!request->renderWords.empty() && request->renderWords.front() == "render") {
    request->renderWords.erase(request->renderWords.begin());
  }
  if (request->renderWords.empty()) {
    return Status::error(
        "no render options: give them after --, e.g. crackfx farm " + request->manager +
        " --chunk 10 -- render --clip Source=plate.exr ... --out out/shot.####.exr");
  }
  std::vector<char*> words = {argv[0]};
  for (auto& word : request->renderWords) words.push_back(word.data());
  status = parseArgs(int(words.size()), words.data(), 1, renderOptionSpecs(), &request->render);
  if (!status.ok()) return Status::error("render options: " + status.message());
  if (!request->render.positional.empty()) {
    return Status::error("render options: unexpected argument '" +
                         request->render.positional.front() + "' (options start with --)");
  }
  if (request->render.value("out").empty()) {
    return Status::error("render options: no output; give --out out/shot.####.exr");
  }
  status = job::parseFrameList(request->render.value("frames", "1"), &request->frames);
  if (!status.ok()) return status;
  // Every chunk would fail on its node for an output that cannot hold the shot's frames.
  status = job::checkOutputPattern(request->render.value("out"), request->frames);
  if (!status.ok()) return Status::error("render options: " + status.message());
  status = intOption(request->farm, "chunk", 10, 1, 1000000, &request->chunkSize);
  if (!status.ok()) return status;
  const bool chunks = request->manager == "chunks";
  for (const char* option :
       {"partition", "max-running", "cpus-per-task", "sbatch", "name", "logs", "dry-run", "wait"}) {
    if (chunks && request->farm.has(option)) {
      return Status::error("--" + std::string(option) + " is an option of farm slurm");
    }
  }
  if (!chunks && request->farm.has("json")) {
    return Status::error("--json is an option of farm chunks");
  }
  return Status::success();
}

std::string absolute(const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  char cwd[PATH_MAX];
  if (::getcwd(cwd, sizeof cwd) == nullptr) return path;
  return std::string(cwd) + "/" + path;
}

std::string thisProgram() {
  char path[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) return "crackfx";
  path[n] = '\0';
  return path;
}

// The cache folder of the shot: --cache, else the last cacheFolder the render options set.
Status cacheFolderOf(const FarmRequest& request, std::string* folder) {
  *folder = request.farm.value("cache");
  if (folder->empty()) {
    for (const std::string& setting : request.render.values("set")) {
      job::ParamSetting parsed;
      if (job::parseSetting(setting, &parsed).ok() && parsed.name == "cacheFolder") {
        *folder = parsed.text;
      }
    }
  }
  if (folder->empty()) {
    return Status::error(
        "no shared cache folder: give --cache DIR, a folder every node sees (on a network file "
        "system), so that the simulation is baked once and read by every chunk");
  }
  *folder = absolute(*folder);
  return Status::success();
}

// The render words without --frames and --resume: each chunk gets its own.
std::vector<std::string> wordsWithoutFrames(const std::vector<std::string>& words) {
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == "--frames") {
      ++i;
      continue;
    }
    if (words[i].rfind("--frames=", 0) == 0 || words[i] == "--resume") continue;
    kept.push_back(words[i]);
  }
  return kept;
}

Status planOf(const FarmRequest& request, job::FarmPlan* plan) {
  Status status = cacheFolderOf(request, &plan->cacheFolder);
  if (!status.ok()) return status;
  plan->program = {request.farm.value("crackfx", thisProgram())};
  plan->renderArgs = wordsWithoutFrames(request.renderWords);
  plan->chunks = job::splitIntoChunks(request.frames, request.chunkSize);
  return Status::success();
}

// ---- farm chunks ----

std::string jsonWords(const std::vector<std::string>& words) {
  std::string out = "[";
  for (std::size_t i = 0; i < words.size(); ++i) {
    out += (i ? ", " : "") + job::jsonQuote(words[i]);
  }
  return out + "]";
}

void printChunksJson(const FarmRequest& request, const job::FarmPlan& plan) {
  std::ostringstream out;
  out << "{\n  \"output\": " << job::jsonQuote(request.render.value("out"))
      << ",\n  \"frames\": " << request.frames.size()
      << ",\n  \"cacheFolder\": " << job::jsonQuote(plan.cacheFolder)
      << ",\n  \"bake\": {\"argv\": " << jsonWords(plan.bakeCommand())
      << ", \"command\": " << job::jsonQuote(job::shellCommand(plan.bakeCommand()))
      << "},\n  \"chunks\": [";
  for (const job::FarmChunk& chunk : plan.chunks) {
    out << (chunk.index ? "," : "") << "\n    {\"index\": " << chunk.index
        << ", \"frames\": " << job::jsonQuote(chunk.framesText)
        << ", \"first\": " << chunk.frames.front() << ", \"last\": " << chunk.frames.back()
        << ", \"count\": " << chunk.frames.size()
        << ", \"argv\": " << jsonWords(plan.chunkCommand(chunk))
        << ", \"command\": " << job::jsonQuote(job::shellCommand(plan.chunkCommand(chunk))) << "}";
  }
  out << "\n  ]\n}\n";
  std::fputs(out.str().c_str(), stdout);
}

void printChunksText(const FarmRequest& request, const job::FarmPlan& plan) {
  std::printf("# %zu frames of %s in %zu chunks of up to %d frames\n", request.frames.size(),
              request.render.value("out").c_str(), plan.chunks.size(), request.chunkSize);
  std::printf("# 1. once, before any chunk: bake the simulation into %s\n",
              plan.cacheFolder.c_str());
  std::printf("%s\n", job::shellCommand(plan.bakeCommand()).c_str());
  std::printf(
      "# 2. then every chunk, on any node, in any order (a rerun renders what is "
      "missing)\n");
  for (const job::FarmChunk& chunk : plan.chunks) {
    std::printf("%s\n", job::shellCommand(plan.chunkCommand(chunk)).c_str());
  }
}

// ---- farm slurm ----

struct SlurmJobs {
  std::string name, logs;
  std::vector<std::string> common;  // sbatch options of both jobs
  std::string bakeScript, chunkScript;
  std::vector<std::string> bakeOptions, chunkOptions;  // the dependency added on submission
};

std::string defaultJobName(const std::string& out) {
  job::OutputPattern pattern;
  job::parseOutputPattern(out, &pattern);
  std::string base = pattern.prefix.substr(pattern.prefix.rfind('/') + 1);
  while (!base.empty() && (base.back() == '.' || base.back() == '_' || base.back() == '-')) {
    base.pop_back();
  }
  std::string name = "crackfx-";
  for (char c : base.empty() ? std::string("shot") : base) {
    name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  }
  return name;
}

// The lines a job script ends with: the exit status of the command just run, explained.
std::string failureReport(const std::string& what) {
  return "status=$?\n"
         "if [ \"$status\" -ne 0 ]; then\n"
         "  if [ \"$status\" -gt 128 ]; then why=\"killed by signal $((status - 128))\"; else "
         "why=\"exit status $status\"; fi\n"
         "  echo \"crackfx farm: " +
         what +
         ": FAILED ($why) on $(hostname); rerun the farm command to submit what is missing\" "
         ">&2\n"
         "fi\n"
         "exit \"$status\"\n";
}

// Renders on the CPUs Slurm gave the job unless the render options say how many.
std::string threadsLine(const FarmRequest& request) {
  if (request.render.has("threads")) return "threads=()\n";
  return "threads=()\n"
         "if [ -n \"${SLURM_CPUS_ON_NODE:-}\" ]; then threads=(--threads \"$SLURM_CPUS_ON_NODE\"); "
         "fi\n";
}

std::string bakeScript(const FarmRequest& request, const job::FarmPlan& plan) {
  std::vector<std::string> bake = plan.bakeCommand();
  return "#!/bin/bash\n"
         "# crackfx farm slurm: bakes the simulation of " +
         request.render.value("out") + " into " + plan.cacheFolder +
         ", once, before the chunks\n"
         "set -u\n" +
         threadsLine(request) + "echo \"crackfx farm: baking the simulation on $(hostname)\"\n" +
         job::shellCommand(bake) + " \"${threads[@]}\"\n" +
         failureReport("the bake (the chunks will not run)");
}

std::string chunkScript(const FarmRequest& request, const job::FarmPlan& plan) {
  std::string script = "#!/bin/bash\n# crackfx farm slurm: chunk $SLURM_ARRAY_TASK_ID of " +
                       request.render.value("out") +
                       ", rendered with the baked simulation; a rerun resumes\n"
                       "set -u\n"
                       "case \"${SLURM_ARRAY_TASK_ID:-}\" in\n";
  for (const job::FarmChunk& chunk : plan.chunks) {
    script += "  " + std::to_string(chunk.index) + ") frames=" + chunk.framesText + " ;;\n";
  }
  script +=
      "  *) echo \"crackfx farm: no chunk '${SLURM_ARRAY_TASK_ID:-}' in this shot\" >&2; exit 2 "
      ";;\n"
      "esac\n";
  script += threadsLine(request);
  script += "echo \"crackfx farm: chunk $SLURM_ARRAY_TASK_ID, frames $frames, on $(hostname)\"\n";
  std::vector<std::string> render = plan.program;
  render.push_back("render");
  render.insert(render.end(), plan.renderArgs.begin(), plan.renderArgs.end());
  render.insert(render.end(), {"--set", "cacheFolder=" + plan.cacheFolder});
  script += job::shellCommand(render) + " --frames \"$frames\" --resume \"${threads[@]}\"\n";
  return script + failureReport("chunk $SLURM_ARRAY_TASK_ID, frames $frames");
}

std::string arraySpec(const std::vector<int>& indices, int maxRunning) {
  std::vector<int> sorted = indices;
  std::string spec = job::frameListText(sorted);  // "0-12", "3,7": sbatch's --array syntax
  if (spec.find('x') != std::string::npos) {      // evenly spaced: Slurm writes a step as ':'
    spec[spec.find('x')] = ':';
  }
  return maxRunning > 0 ? spec + "%" + std::to_string(maxRunning) : spec;
}

Status slurmJobsOf(const FarmRequest& request, const job::FarmPlan& plan,
                   const std::vector<int>& chunks, SlurmJobs* jobs) {
  int maxRunning = 0, cpus = 0;
  Status status = intOption(request.farm, "max-running", 0, 1, 1000000, &maxRunning);
  if (!status.ok()) return status;
  status = intOption(request.farm, "cpus-per-task", 0, 1, 4096, &cpus);
  if (!status.ok()) return status;
  jobs->name = request.farm.value("name", defaultJobName(request.render.value("out")));
  jobs->logs = absolute(
      request.farm.value("logs", io::folderOf(request.render.value("out")) + "/farm-logs"));
  char cwd[PATH_MAX];
  jobs->common = {"--chdir=" + std::string(::getcwd(cwd, sizeof cwd) ? cwd : "."), "--requeue"};
  if (request.farm.has("partition")) {
    jobs->common.push_back("--partition=" + request.farm.value("partition"));
  }
  if (cpus > 0) jobs->common.push_back("--cpus-per-task=" + std::to_string(cpus));
  for (const std::string& extra : request.farm.values("sbatch")) jobs->common.push_back(extra);
  jobs->bakeOptions = jobs->common;
  jobs->bakeOptions.insert(jobs->bakeOptions.end(),
                           {"--job-name=" + jobs->name + "-bake",
                            "--output=" + jobs->logs + "/" + jobs->name + "-bake-%j.log"});
  jobs->chunkOptions = jobs->common;
  jobs->chunkOptions.insert(
      jobs->chunkOptions.end(),
      {"--job-name=" + jobs->name, "--array=" + arraySpec(chunks, maxRunning),
       "--output=" + jobs->logs + "/" + jobs->name + "-%A_%a.log", "--kill-on-invalid-dep=yes"});
  jobs->bakeScript = bakeScript(request, plan);
  jobs->chunkScript = chunkScript(request, plan);
  return Status::success();
}

std::string sbatchLine(const std::vector<std::string>& options, const std::string& script) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script);
  return job::shellCommand(argv);
}

Status writeScript(const std::string& path, const std::string& text) {
  return io::writeFileAtomically(path, [&](const std::string& temp) {
    std::ofstream file(temp);
    file << text;
    file.close();
    return file ? Status::success() : Status::error("cannot write the job script");
  });
}

Status makeFolder(const std::string& folder) {
  std::string output;
  if (runProgram({"mkdir", "-p", folder}, &output) != 0) {
    return Status::error("cannot create the logs folder '" + folder + "': " + output +
                         "; choose another with --logs");
  }
  return Status::success();
}

// The chunks of `plan` that lack a finished frame, less those still queued or running.
void chunksToSubmit(const job::FarmPlan& plan, const job::FrameSplit& split,
                    const std::set<int>& queued, std::vector<int>* chunks) {
  const std::set<int> missing(split.missing.begin(), split.missing.end());
  for (const job::FarmChunk& chunk : plan.chunks) {
    bool lacking = false;
    for (int frame : chunk.frames) lacking = lacking || missing.count(frame) != 0;
    if (lacking && queued.count(chunk.index) == 0) chunks->push_back(chunk.index);
  }
}

// Opens the shot as its chunks will render it, to check the options and find the frames that
// are finished already.
Status splitFrames(const FarmRequest& request, const job::FarmPlan& plan, Console& console,
                   std::unique_ptr<RenderSetup>* shot, Args* args, job::FrameSplit* split) {
  std::vector<std::string> words = {"render"};
  words.insert(words.end(), plan.renderArgs.begin(), plan.renderArgs.end());
  words.insert(words.end(), {"--set", "cacheFolder=" + plan.cacheFolder, "--frames",
                             request.render.value("frames", "1")});
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  Status status = parseArgs(int(argv.size()), argv.data(), 1, renderOptionSpecs(), args);
  if (!status.ok()) return status;
  *shot = std::make_unique<RenderSetup>(*args, console);
  status = (*shot)->open(RenderSetup::Purpose::Render);
  if (!status.ok()) return status;
  return job::splitFinishedFrames((*shot)->instance(), (*shot)->frames(), (*shot)->output(),
                                  (*shot)->passes(), split);
}

Status reportFrames(RenderSetup& shot, const SlurmJobs& jobs, Console& console) {
  job::FrameSplit split;
  Status status = job::splitFinishedFrames(shot.instance(), shot.frames(), shot.output(),
                                           shot.passes(), &split);
  if (!status.ok()) return status;
  if (split.missing.empty()) {
    console.info("all " + std::to_string(split.finished.size()) + " frames are finished");
    return Status::success();
  }
  return Status::error(std::to_string(split.missing.size()) + " of " +
                       std::to_string(shot.frames().size()) + " frames are missing (" +
                       job::frameListText(split.missing) + "): the logs in " + jobs.logs +
                       " say why; rerun this command to submit what is missing");
}

Status submitToSlurm(const FarmRequest& request, const job::FarmPlan& plan, Console& console) {
  std::unique_ptr<RenderSetup> shot;
  Args shotArgs;
  job::FrameSplit split;
  Status status = splitFrames(request, plan, console, &shot, &shotArgs, &split);
  if (!status.ok()) return status;
  const bool dryRun = request.farm.has("dry-run");
  SlurmJobs jobs;
  std::set<int> queued;
  if (!dryRun) {
    const std::string name =
        request.farm.value("name", defaultJobName(request.render.value("out")));
    status = queuedTasks(name, &queued);
    if (!status.ok()) return status;
  }
  std::vector<int> chunks;
  chunksToSubmit(plan, split, queued, &chunks);
  if (split.missing.empty()) {
    console.info("all " + std::to_string(split.finished.size()) + " frames of " +
                 request.render.value("out") + " are finished: nothing to submit");
    return Status::success();
  }
  if (chunks.empty()) {
    console.info("the chunks of the " + std::to_string(split.missing.size()) +
                 " missing frames are all still queued or running: nothing to submit");
    return Status::success();
  }
  status = slurmJobsOf(request, plan, chunks, &jobs);
  if (!status.ok()) return status;
  const std::string bakePath = jobs.logs + "/" + jobs.name + "-bake.sh";
  const std::string chunkPath = jobs.logs + "/" + jobs.name + "-chunks.sh";
  if (dryRun) {
    std::vector<std::string> chunkOptions = jobs.chunkOptions;
    chunkOptions.push_back("--dependency=afterok:BAKE_JOB_ID");
    std::printf("# the bake job: %s\n%s\n%s\n", bakePath.c_str(),
                sbatchLine(jobs.bakeOptions, bakePath).c_str(), jobs.bakeScript.c_str());
    std::printf("# the chunk array, once the bake job has succeeded: %s\n%s\n%s", chunkPath.c_str(),
                sbatchLine(chunkOptions, chunkPath).c_str(), jobs.chunkScript.c_str());
    return Status::success();
  }
  status = makeFolder(jobs.logs);
  if (status.ok()) status = writeScript(bakePath, jobs.bakeScript);
  if (status.ok()) status = writeScript(chunkPath, jobs.chunkScript);
  if (!status.ok()) return status;
  std::string bakeId, arrayId;
  status = submitJob(jobs.bakeOptions, bakePath, &bakeId);
  if (!status.ok()) return status;
  std::vector<std::string> chunkOptions = jobs.chunkOptions;
  chunkOptions.push_back("--dependency=afterok:" + bakeId);
  status = submitJob(chunkOptions, chunkPath, &arrayId);
  if (!status.ok()) return Status::error(status.message() + " (bake job " + bakeId + " stays)");
  console.info("submitted bake job " + bakeId + " and chunk array " + arrayId + " (" +
               std::to_string(chunks.size()) + " of " + std::to_string(plan.chunks.size()) +
               " chunks, " + std::to_string(split.missing.size()) + " frames missing of " +
               std::to_string(request.frames.size()) + ")");
  console.info("watch: squeue -n " + jobs.name + "," + jobs.name + "-bake; logs: " + jobs.logs +
               "; cancel: scancel " + bakeId + " " + arrayId);
  if (!request.farm.has("wait")) return Status::success();
  status = waitForJobs({bakeId, arrayId});
  if (!status.ok()) return status;
  return reportFrames(*shot, jobs, console);
}

}  // namespace

int runFarmCommand(int argc, char** argv) {
  FarmRequest request;
  request.manager = argc > 1 ? argv[1] : "";
  if (request.manager == "--help" || request.manager == "-h" || request.manager == "help") {
    help();
    return 0;
  }
  if (request.manager != "slurm" && request.manager != "chunks") {
    std::fprintf(
        stderr,
        "crackfx: error: farm needs slurm or chunks, e.g. crackfx farm slurm --chunk 10 "
        "-- render --clip Source=plate.exr ... --out out/shot.####.exr (crackfx farm --help)\n");
    return 2;
  }
  Status status = parseFarmRequest(argc, argv, &request);
  if (!status.ok()) {
    std::fprintf(stderr, "crackfx: error: %s\n", status.message().c_str());
    return 2;
  }
  if (request.farm.has("help")) {
    help();
    return 0;
  }
  job::FarmPlan plan;
  status = planOf(request, &plan);
  if (!status.ok()) {
    std::fprintf(stderr, "crackfx: error: %s\n", status.message().c_str());
    return 2;
  }
  if (request.manager == "chunks") {
    request.farm.has("json") ? printChunksJson(request, plan) : printChunksText(request, plan);
    return 0;
  }
  Console console(request.farm.has("quiet"), false);
  status = submitToSlurm(request, plan, console);
  if (!status.ok()) {
    console.error(status.message());
    return 1;
  }
  return 0;
}

Command farmCommand() {
  return {"farm", "  crackfx farm slurm|chunks [farm options] -- render [render options]",
          runFarmCommand};
}

}  // namespace crackfx::cli
