#include "common/genome/genome_identity.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

namespace evosig::genome {

std::string GenomeIdentity(const v1::Genome& genome) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    genome.SerializeToCodedStream(&coded);
  }
  return bytes;
}

}  // namespace evosig::genome
